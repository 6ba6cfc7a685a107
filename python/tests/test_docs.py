"""The examples of docs/python.md are the module's own output (doctest)."""

import doctest

from conftest import SOURCE_DIR


def test_python_md_examples(monkeypatch):
    monkeypatch.chdir(SOURCE_DIR)
    result = doctest.testfile(str(SOURCE_DIR / "docs" / "python.md"), module_relative=False,
                              optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.attempted >= 20
    assert result.failed == 0
