"""wrenchcert: exact stability and internal-force answers for contact tasks.

Floats may propose, exact arithmetic decides: the polyhedron P of possible
wrenches is built exactly (GMP rationals), and the stability measure z, the
LP measure z1 and the internal-force verdict are exact values.  This module
is the C++ library's Python face (docs/python.md)::

    import numpy as np, wrenchcert
    case = wrenchcert.contacts_case(P, N, mu=0.5, weight=1, gravity=(0, 0, -1))
    a = wrenchcert.analyze(case)
    a.verdict, a.z, a.z1.squared, a.polyhedron.A

Errors are wrenchcert.InputError (with .path, .pointer, .message: the CLI's
text), OutputError, InternalError; verdicts are values, never exceptions.
"""

import json as _json
import os as _os

from . import _build
from ._errors import Error, InputError, InternalError, OutputError, UsageError
from ._exact import ExactReal
from ._wrenchcert import (
    Analysis,
    Case,
    CheckResult,
    CrosscheckResult,
    FixtureOutcome,
    Limits,
    Polyhedron,
    __version__,
)
from . import _wrenchcert

__all__ = [
    "__version__", "load_case", "contacts_case", "matrix_case", "analyze", "check", "crosscheck",
    "verify_fixtures", "Case", "Analysis", "Polyhedron", "ExactReal", "Limits", "CheckResult",
    "CrosscheckResult", "FixtureOutcome", "FixtureReport", "Error", "InputError", "UsageError", "OutputError",
    "InternalError",
]


_DEFAULT_LIMITS = Limits()  # never handed out: _limits(None) is only read


def _limits(limits):
    if limits is None:
        return _DEFAULT_LIMITS
    if isinstance(limits, Limits):
        return limits
    if isinstance(limits, dict):
        return Limits(**limits)
    raise TypeError(f"limits must be a wrenchcert.Limits, a dict of its fields or None, got {type(limits).__name__}")


def _flag(value, name):
    if not isinstance(value, bool):
        raise TypeError(f"{name} must be True or False, got {value!r}")
    return value


def load_case(source, *, limits=None, decimals=None):
    """Read a case (docs/case-format.md) into a validated, immutable Case.

    ``source`` is a path (str or os.PathLike; "-" reads standard input), the
    JSON text itself (a str starting with "{", or bytes), a dict of the same
    structure (numbers by the float rule: floats are their exact binary
    value unless ``decimals=k`` rounds them, see docs/python.md#numbers), or
    a Case (returned as is, or read again when ``limits`` are given).
    ``limits``: a Limits or a dict of its fields (the CLI's --max-* options).
    Raises InputError (with .path and .pointer) for an invalid case.
    """
    if decimals is not None and not isinstance(source, dict):
        raise ValueError("decimals applies to a case given as a dict (files and JSON text are read exactly)")
    if isinstance(source, Case):
        if limits is None:
            return source
        return _wrenchcert._parse_case(source.text.encode(), source.source, _limits(limits))
    lim = _limits(limits)
    if isinstance(source, dict):
        return _wrenchcert._parse_case(_build.case_text_from_dict(source, decimals).encode(), "<dict>", lim)
    if isinstance(source, (bytes, bytearray)):
        return _wrenchcert._parse_case(bytes(source), "<string>", lim)
    if _build.is_json_text(source):
        return _wrenchcert._parse_case(source.encode(), "<string>", lim)
    if isinstance(source, (str, _os.PathLike)):
        return _wrenchcert._load_case_file(_os.fspath(source), lim)
    raise TypeError(f"load_case: expected a path, JSON text, a dict or a Case, got {type(source).__name__}")


def contacts_case(positions, normals, mu, *, kinds=None, edges=None, forces=None, com=None, weight=None,
                  gravity=None, inertia=None, inertia_factor=None, reference_point=None, names=None, pyramid=None,
                  name=None, decimals=None, limits=None):
    """A geometry-mode case from contact arrays (as hpp's setNewContacts(P, N, mu) or Klampt's contact lists).

    ``positions``, ``normals``: N x 2 (planar) or N x 3 (spatial) arrays; the
    normals point into the object and need not be unit vectors.  ``mu``: one
    friction coefficient or one per contact.  ``kinds``: "environment"
    (default), "position_controlled" or "force_controlled", one for all or one
    per contact; ``forces``: one entry per contact, None or the commanded
    force of a force-controlled contact (a contact with a force is
    force-controlled unless ``kinds`` says otherwise).  ``edges``: pyramid
    edges, one for all or per contact (default: the format's, 2 planar and 4
    spatial).  ``com``, ``reference_point``, ``weight`` (default 0: no
    gravity), ``gravity`` (direction; default (0, -1) planar, (0, 0, -1)
    spatial), ``inertia`` (n x n, default identity), ``inertia_factor``,
    ``pyramid`` ("inscribed" or "circumscribed"), ``names``, ``name``: as the
    case file fields of the same meaning.

    Numbers follow the float rule (docs/python.md#numbers): a float is its
    exact binary value unless ``decimals=k`` rounds it to k decimals; ints,
    Fractions, Decimals and decimal strings are exact.  The case is the JSON
    text ``Case.text``, read by the C++ case reader like a file; an invalid
    one raises InputError whose pointer names that JSON (/contacts/2/normal
    is normals[2]).
    """
    text = _build.contacts_case_text(positions, normals, mu, kinds=kinds, edges=edges, forces=forces, com=com,
                                     weight=weight, gravity=gravity, inertia=inertia, inertia_factor=inertia_factor,
                                     reference_point=reference_point, names=names, pyramid=pyramid, name=name,
                                     decimals=decimals)
    return _wrenchcert._parse_case(text.encode(), "<contacts_case>", _limits(limits))


def matrix_case(W0, W=None, Q_known=None, inertia=None, *, inertia_factor=None, name=None, decimals=None,
                limits=None):
    """A matrix-mode case (docs/case-format.md#matrix-mode) from arrays.

    ``W0``: n x c0, the internal-force columns; ``W``: n x c, the free
    columns of P = Q_known + {W k : k >= 0} (without it there is no P and no
    stability result); ``Q_known``: n-vector; ``inertia``, ``inertia_factor``:
    n x n.  Numbers by the float rule, as contacts_case.
    """
    text = _build.matrix_case_text(W0, W, Q_known, inertia, inertia_factor=inertia_factor, name=name,
                                   decimals=decimals)
    return _wrenchcert._parse_case(text.encode(), "<matrix_case>", _limits(limits))


def analyze(case, *, quality=False, certificate=False, hull="automatic", limits=None):
    """Analyse a case exactly: P, the verdict, z, z1, the internal force.

    ``case``: a Case or anything load_case takes.  ``certificate=True`` also
    makes the certificate (Analysis.certificate, the text `analyze
    --certificate` writes; check it with wrenchcert.check or `wrenchcert
    check`).  ``hull``: "automatic" (qhull proposes, every facet verified
    exactly, CGAL as the fallback), "cgal" or "triangulation_dd".
    ``quality=True`` also computes the grasp and balance measures (force
    closure, epsilon of GWS_L1 and GWS_Linf, volume, generator margin,
    support region: docs/theory.md §9); they appear in ``to_json()`` as the
    ``quality`` object of `wrenchcert analyze --quality --json`.
    ``limits``: a Limits or dict (max_generators and max_facets bound P's
    generators and facets, the others apply when the case is read).  The GIL
    is released while it runs.
    """
    _flag(quality, "quality")
    _flag(certificate, "certificate")
    c = case if isinstance(case, Case) and limits is None else load_case(case, limits=limits)
    return _wrenchcert._analyze(c, certificate, hull, _limits(limits), quality)


def _read_bytes(path):
    with open(_os.fspath(path), "rb") as f:
        return f.read()


def check(certificate, *, case=None, limits=None):
    """Verify a certificate with rational arithmetic only (as `wrenchcert check`).

    ``certificate``: a path, its JSON text (str or bytes), a dict, or an
    Analysis made with certificate=True; a reference file written by
    `wrenchcert certify` is checked too.  ``case``: optionally a case file
    path or a Case the certificate must be about (same SHA-256, same
    content; `check --case`).  Returns a CheckResult (true iff every claim
    holds); raises InputError only for a malformed certificate.
    """
    lim = _limits(limits)
    case_path = case_text = None
    if case is not None:
        if isinstance(case, Case):
            case_text, case_path = case.text.encode(), case.source
        elif isinstance(case, (str, _os.PathLike)):
            case_path = _os.fspath(case)
        else:
            raise TypeError(f"check: case must be a path or a Case, got {type(case).__name__}")
    if isinstance(certificate, Analysis):
        if certificate.certificate is None:
            raise ValueError("this Analysis has no certificate: use analyze(case, certificate=True)")
        text, source = certificate.certificate.encode(), "<certificate>"
    elif isinstance(certificate, dict):
        text, source = _json.dumps(certificate).encode(), "<dict>"
    elif isinstance(certificate, (bytes, bytearray)):
        text, source = bytes(certificate), "<string>"
    elif _build.is_json_text(certificate):
        text, source = certificate.encode(), "<string>"
    elif isinstance(certificate, (str, _os.PathLike)):
        path = _os.fspath(certificate)
        if case_text is None:
            return _wrenchcert._check_file(path, case_path, lim)
        text, source = _read_bytes(path), path
    else:
        raise TypeError(f"check: expected a path, JSON text, a dict or an Analysis, got {type(certificate).__name__}")
    if case_path is not None and case_text is None:
        case_text = _read_bytes(case_path)
    return _wrenchcert._check_text(text, source, case_text, case_path or "", lim)


def crosscheck(case, tolerance=1e-9, *, limits=None):
    """The exact analysis against the seed's floating-point LPs (GLPK), as `wrenchcert crosscheck`.

    Returns a CrosscheckResult: agree, borderline, the exact and float z1,
    reasons; to_json() is the case's entry of `crosscheck --json`.
    """
    return _wrenchcert._crosscheck(load_case(case, limits=limits), float(tolerance))


class FixtureReport:
    """The outcomes of verify_fixtures: true iff every fixture passed."""

    def __init__(self, outcomes):
        self.outcomes = list(outcomes)
        self.bad_input = sum(o.bad_input for o in self.outcomes)
        self.failed = sum(not o.passed and not o.bad_input for o in self.outcomes)
        self.passed = len(self.outcomes) - self.failed - self.bad_input

    @property
    def ok(self):
        return self.failed == 0 and self.bad_input == 0

    def __bool__(self):
        return self.ok

    def __len__(self):
        return len(self.outcomes)

    def __iter__(self):
        return iter(self.outcomes)

    def __repr__(self):
        return (f"<wrenchcert.FixtureReport {len(self)} fixture(s): {self.passed} passed, {self.failed} failed, "
                f"{self.bad_input} bad input>")


def verify_fixtures(path, *, limits=None):
    """Check a fixtures file (JSON or CSV, docs/crosscheck.md) against exact references, as `verify-fixtures`."""
    return FixtureReport(_wrenchcert._verify_fixtures(_os.fspath(path), _limits(limits)))
