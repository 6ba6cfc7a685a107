"""Errors as exceptions: InputError with path, pointer and the CLI's text."""

import pickle

import pytest

import wrenchcert
from conftest import SOURCE_DIR, run_cli

HOSTILE = SOURCE_DIR / "tests" / "hostile"


def hostile_analyze_cases():
    rows = []
    for line in (HOSTILE / "expected.tsv").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        file, command, code, _ = (line.split("\t") + [""])[:4]
        if command == "analyze" and code == "2":
            rows.append(file)
    return rows


def cli_message(stderr: bytes) -> str:
    """The message the CLI printed, its terminal escaping undone (printable
    text is printed as is but for the backslash, which is doubled)."""
    text = stderr.decode()
    assert text.startswith("wrenchcert: error: ") and text.endswith("\n") and text.count("\n") == 1, text
    message = text[len("wrenchcert: error: "):-1]
    assert "\\" not in message.replace("\\\\", ""), "an escape other than \\\\: compare by hand"
    return message.replace("\\\\", "\\")


@pytest.mark.parametrize("name", hostile_analyze_cases())
def test_hostile_inputs_raise_the_cli_text(name, monkeypatch):
    monkeypatch.chdir(HOSTILE)
    cli = run_cli("analyze", name, cwd=HOSTILE)
    assert cli.returncode == 2
    with pytest.raises(wrenchcert.InputError) as e:
        wrenchcert.load_case(name)
    assert e.value.path == name
    assert str(e.value) == e.value.message == cli_message(cli.stderr)
    # The same bytes given as text: the same message but for the name.
    data = (HOSTILE / name).read_bytes()
    with pytest.raises(wrenchcert.InputError) as t:
        wrenchcert.load_case(data)
    assert t.value.path == "<string>" and t.value.pointer == e.value.pointer
    assert t.value.message == "<string>" + e.value.message[len(name):]


def test_path_pointer_expected(tmp_path):
    case = tmp_path / "case.json"
    case.write_text('{"dimension": 2, "contacts": [{"kind": "environment", "position": [0, "half"], '
                    '"normal": [0, 1]}]}')
    with pytest.raises(wrenchcert.InputError) as e:
        wrenchcert.analyze(case)
    err = e.value
    assert err.path == str(case)
    assert err.pointer == "/contacts/0/position/1"
    assert err.expected.startswith("expected a number")
    assert err.message == f"{case}: at /contacts/0/position/1: {err.expected}"
    assert err.message == cli_message(run_cli("analyze", case).stderr)
    assert isinstance(err, ValueError) and isinstance(err, wrenchcert.Error)
    again = pickle.loads(pickle.dumps(err))
    assert (again.message, again.path, again.pointer, again.expected) == (err.message, err.path, err.pointer, err.expected)


def test_unknown_field_in_a_dict():
    with pytest.raises(wrenchcert.InputError) as e:
        wrenchcert.load_case({"dimension": 2, "contacts": [], "frction": {"mu": 1}})
    assert e.value.path == "<dict>" and e.value.pointer == "/frction"
    assert "unknown field \"frction\"" in e.value.message


def test_missing_file(tmp_path):
    missing = tmp_path / "missing.json"
    with pytest.raises(wrenchcert.InputError) as e:
        wrenchcert.load_case(missing)
    assert e.value.path == str(missing) and e.value.pointer == ""
    assert e.value.message == cli_message(run_cli("analyze", missing).stderr)


def test_batch_and_check_errors(tmp_path):
    with pytest.raises(wrenchcert.InputError) as e:
        wrenchcert.crosscheck(HOSTILE / "nan_string.json")
    assert e.value.pointer == "/friction/mu"
    with pytest.raises(wrenchcert.InputError) as e:
        wrenchcert.check(HOSTILE / "empty.json")
    assert "malformed JSON" in e.value.message
    assert e.value.message == cli_message(run_cli("check", HOSTILE / "empty.json").stderr)
    fixtures = tmp_path / "f.json"
    fixtures.write_text('{"fixtures": [{"case": "x.json", "quantity": "zz", "value": 1}]}')
    with pytest.raises(wrenchcert.InputError) as e:
        wrenchcert.verify_fixtures(fixtures)
    assert e.value.pointer == "/fixtures/0/quantity"
    assert e.value.message == cli_message(run_cli("verify-fixtures", fixtures).stderr)


def test_error_classes():
    assert issubclass(wrenchcert.OutputError, OSError) and issubclass(wrenchcert.InternalError, RuntimeError)
    e = wrenchcert.OutputError("cannot write x: No space left on device", "x", "No space left on device")
    assert str(e) == e.message and e.reason == "No space left on device"
