"""check, crosscheck, verify_fixtures: the library's answers, as the CLI gives them."""

import json

import wrenchcert
from conftest import SEED, SOURCE_DIR, run_cli


def test_certificate_made_in_python_passes_the_cli_check(tmp_path):
    a = wrenchcert.analyze(wrenchcert.contacts_case(
        [[0, -1], [-1, 0], [1, "1/2"]], [[0, 1], [1, 0], [-1, 0]], "1/4",
        kinds=["environment", "environment", "force_controlled"], forces=[None, None, ["-3/10", 0]],
        weight=1, gravity=[0, -1]), certificate=True)
    cert = tmp_path / "seed.cert.json"
    cert.write_text(a.certificate)
    cli = run_cli("check", cert)
    assert cli.returncode == 0, cli.stderr
    assert b"holds" in cli.stdout
    # Bound to the case file written from the Case's text.
    case = tmp_path / "seed.json"
    case.write_text(a.case.text)
    assert run_cli("check", cert, "--case", case).returncode == 0
    r = wrenchcert.check(cert, case=case)
    assert r.ok and r.case_binding == "case_file" and r.z_exact
    assert wrenchcert.check(a) and wrenchcert.check(a.certificate) and wrenchcert.check(json.loads(a.certificate))
    assert wrenchcert.check(cert, case=a.case).ok
    assert wrenchcert.check(a, case=case).ok


def test_a_false_claim_does_not_hold(tmp_path):
    a = wrenchcert.analyze(SEED, certificate=True)
    doc = json.loads(a.certificate)
    assert doc["stability"]["z"]["squared"] == "4489/129200"
    doc["stability"]["z"]["squared"] = "4490/129200"
    r = wrenchcert.check(doc)
    assert not r and not r.ok and r.failed_claim.startswith("/stability") and r.message
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    cli = run_cli("check", bad)
    assert cli.returncode == 4 and r.failed_claim.encode() in cli.stderr
    # About another case: the claim /case fails.
    other = wrenchcert.load_case(SOURCE_DIR / "cases/planar_box_on_floor_friction.json")
    r = wrenchcert.check(a, case=other)
    assert not r.ok and r.failed_claim == "/case"


def test_crosscheck_as_the_cli():
    path = SOURCE_DIR / "cases/borderline/tipping_limit_fifths.json"
    r = wrenchcert.crosscheck(path)
    cli = run_cli("crosscheck", path, "--json")
    assert json.loads(cli.stdout) == [r.as_dict()]
    assert json.loads(r.to_json()) == r.as_dict()
    text = run_cli("crosscheck", path).stdout.decode()
    assert text.startswith(r.to_text())
    assert r.borderline == ("[BORDERLINE]" in text)
    seed = wrenchcert.crosscheck(SEED)
    assert seed.agree and bool(seed) and seed.verdict == "stable" and seed.internal_force == "never"
    assert seed.z1 == wrenchcert.analyze(SEED).z1
    assert abs(seed.float_z1 - 67 / 340) < 1e-12 and seed.float_status == "optimal"


def test_verify_fixtures_as_the_cli(tmp_path):
    fixtures = tmp_path / "fixtures.json"
    fixtures.write_text(json.dumps({"fixtures": [
        {"case": str(SEED), "quantity": "z_squared", "value": "4489/129200"},
        {"case": str(SEED), "quantity": "z1", "value": "67/340"},
        {"case": str(SEED), "quantity": "z", "value": "0.1864", "tolerance": "0.0001"},
        {"case": str(SEED), "quantity": "z", "value": "0.1864"},
        {"case": "missing.json", "quantity": "z", "value": "1"},
    ]}))
    report = wrenchcert.verify_fixtures(fixtures)
    assert (report.passed, report.failed, report.bad_input) == (3, 1, 1) and not report
    assert [o.passed for o in report] == [True, True, True, False, False]
    irrational = report.outcomes[3]
    assert irrational.reference == "sqrt(4489/129200)" and "irrational" in irrational.reason
    assert report.outcomes[4].bad_input and "missing.json" in report.outcomes[4].reason
    cli = run_cli("verify-fixtures", fixtures, "--json")
    assert cli.returncode == 5
    assert json.loads(cli.stdout)["fixtures"] == [o.as_dict() for o in report]
