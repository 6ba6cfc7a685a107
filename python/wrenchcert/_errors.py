"""wrenchcert's errors as Python exceptions (docs/python.md#errors).

The compiled module raises these for the C++ errors of wrenchcert/error.h;
``str(e)`` and ``e.message`` are the text the CLI prints after
``wrenchcert: error:``.  Results never raise: a verdict such as
``non_equilibrium`` or a certificate that does not hold is a value.
"""


class Error(Exception):
    """Base class of wrenchcert's errors."""

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message

    def __str__(self) -> str:
        return self.message


class InputError(Error, ValueError):
    """A case, certificate or fixtures input is invalid (CLI exit code 2).

    ``path``: the file (or the ``<...>`` name of an input made in Python);
    ``pointer``: where in it, a JSON pointer such as ``/contacts/2/normal``
    (``""`` when the whole input is concerned); ``expected``: what was expected
    there; ``message``: all three as one sentence, the CLI's text.
    """

    def __init__(self, message: str, path: str = "", pointer: str = "", expected: str = ""):
        super().__init__(message)
        self.path = path
        self.pointer = pointer
        self.expected = expected
        self.args = (message, path, pointer, expected)  # pickles whole


class UsageError(Error, ValueError):
    """A request that cannot be carried out as given (CLI exit code 64)."""

    def __init__(self, message: str, subject: str = ""):
        super().__init__(message)
        self.subject = subject
        self.args = (message, subject)


class OutputError(Error, OSError):
    """Writing an output failed (CLI exit code 74); ``reason`` is the system's."""

    def __init__(self, message: str, path: str = "", reason: str = ""):
        Error.__init__(self, message)
        self.path = path
        self.reason = reason
        self.args = (message, path, reason)


class InternalError(Error, RuntimeError):
    """An internal invariant of wrenchcert failed: a bug (CLI exit code 3)."""

    def __init__(self, message: str, where: str = ""):
        super().__init__(message)
        self.where = where
        self.args = (message, where)
