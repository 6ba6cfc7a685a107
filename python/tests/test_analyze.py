"""load_case, analyze, the report: the same bytes as the CLI for every case."""

import json
from fractions import Fraction

import pytest

import wrenchcert
from conftest import SEED, SOURCE_DIR, all_cases, run_cli

CASES = [str(p.relative_to(SOURCE_DIR)) for p in all_cases()]


def test_there_are_cases():
    assert len(CASES) >= 30


@pytest.mark.parametrize("path", CASES)
def test_json_and_text_identical_to_the_cli(path, monkeypatch):
    # Relative paths from the source tree, as a user types them: the report
    # names the case by the path it was given.
    monkeypatch.chdir(SOURCE_DIR)
    analysis = wrenchcert.analyze(path)
    cli = run_cli("analyze", path, "--json", cwd=SOURCE_DIR)
    assert cli.returncode == 0, cli.stderr
    assert analysis.to_json().encode() == cli.stdout
    text = run_cli("analyze", path, cwd=SOURCE_DIR)
    assert text.returncode == 0, text.stderr
    assert analysis.to_text().encode() == text.stdout


def test_digits_as_the_cli():
    a = wrenchcert.analyze(SEED)
    assert a.to_json(digits=40).encode() == run_cli("analyze", SEED, "--json", "--digits", "40").stdout
    for bad in (14, 1001):
        with pytest.raises(ValueError, match=r"digits must be an integer in \[15, 1000\]"):
            a.to_json(digits=bad)


def test_seed_values():
    # docs/theory.md §8.2-8.4, derived by hand.
    a = wrenchcert.analyze(SEED)
    assert a.verdict == "stable"
    assert a.internal_force == "never"
    assert a.z.squared == Fraction(4489, 129200)
    assert a.z.sign == 1 and a.z.value is None
    assert str(a.z) == "sqrt(4489/129200)"
    assert a.z1 == Fraction(67, 340) and a.z1.value == Fraction(67, 340)
    assert a.z1.squared == Fraction(4489, 115600)
    P = a.polyhedron
    facets = {(tuple(row), b) for row, b in zip(P.A_exact.tolist(), P.b_exact.tolist())}
    assert facets == {((-1, 0, 1), Fraction(9, 20)), ((-3, -5, -17), Fraction(67, 20)),
                      ((-5, -3, 17), Fraction(141, 20)), ((0, -1, -1), Fraction(17, 20))}
    assert all(isinstance(x, Fraction) for x in P.b_exact)
    assert P.A.dtype.name == "float64" and P.A.shape == (4, 3) and P.b.shape == (4,)
    assert P.A_eq.shape == (0, 3) and P.A_eq_exact.shape == (0, 3)
    assert not P.A.flags.writeable
    assert P.facet_count == len(P) == 4 and not P.bounded and not P.whole_space and P.dimension == 3
    nf = a.nearest_facet
    assert tuple(P.A_exact[nf]) == (-3, -5, -17)
    assert a.weakest_direction_exact == [3, 5, 17]
    assert a.weakest_direction == pytest.approx([3 / 323 ** 0.5, 5 / 323 ** 0.5, 17 / 323 ** 0.5], rel=1e-15)
    assert a.contact_motion == {"floor": "slides", "wall": "slides", "robot": "force_controlled"}


def test_case_object():
    c = wrenchcert.load_case(SEED)
    assert c.name == "seed square, force-controlled robot"
    assert c.source == str(SEED)
    assert c.text == SEED.read_text()
    assert c.mode == "geometry" and c.dimension == 2 and c.wrench_dimension == 3
    assert c.contacts == ["floor", "wall", "robot"]
    assert wrenchcert.load_case(c) is c


def test_text_dict_and_bytes_forms_are_the_same_case():
    text = SEED.read_text()
    reference = json.loads(wrenchcert.analyze(SEED).to_json())
    for source, name in ((text, "<string>"), (text.encode(), "<string>"), (json.loads(text), "<dict>")):
        c = wrenchcert.load_case(source)
        assert c.source == name
        doc = json.loads(wrenchcert.analyze(c).to_json())
        assert doc["case"]["source"] == name
        doc["case"]["source"] = reference["case"]["source"]
        assert doc == reference


def test_matrix_mode_without_W_has_no_polyhedron():
    a = wrenchcert.analyze(SOURCE_DIR / "cases/seed/seed_W0_force_controlled.json")
    assert a.polyhedron is None and a.verdict is None and a.z is None and a.z1 is None
    assert a.weakest_direction is None and a.nearest_facet is None
    assert a.internal_force == "never"


def test_infeasible_has_no_measure():
    a = wrenchcert.analyze(SOURCE_DIR / "cases/planar_pusher_commanded_to_pull_infeasible.json")
    assert a.verdict == "infeasible" and a.z is None and a.z1 is None
    assert a.polyhedron.empty and a.polyhedron.empty_contact == a.infeasible_contact


def test_hull_methods_agree():
    path = SOURCE_DIR / "cases/spatial_four_finger_force_closure.json"
    auto = wrenchcert.analyze(path)
    for method in ("cgal", "triangulation_dd"):
        other = wrenchcert.analyze(path, hull=method)
        assert other.z == auto.z and other.z1 == auto.z1 and other.verdict == auto.verdict
    with pytest.raises(ValueError, match="hull must be"):
        wrenchcert.analyze(path, hull="qhull")


def test_options_are_checked():
    with pytest.raises(TypeError, match="quality must be True or False"):
        wrenchcert.analyze(SEED, quality="yes")
    with pytest.raises(TypeError, match="certificate must be True or False"):
        wrenchcert.analyze(SEED, certificate="cert.json")
    with pytest.raises(TypeError, match="limits must be"):
        wrenchcert.analyze(SEED, limits=5)
    with pytest.raises(ValueError, match="decimals applies to a case given as a dict"):
        wrenchcert.load_case(SEED, decimals=2)


def test_limits_apply_when_reading_and_analysing():
    with pytest.raises(wrenchcert.InputError, match="max-contacts"):
        wrenchcert.analyze(SEED, limits={"max_contacts": 2})
    c = wrenchcert.load_case(SEED)
    with pytest.raises(wrenchcert.InputError, match="max-contacts"):
        wrenchcert.analyze(c, limits=wrenchcert.Limits(max_contacts=2))  # a Case is read again under the limits
    assert wrenchcert.Limits().max_generators == 1024
    assert "max_joints=16" in repr(wrenchcert.Limits())


def test_certificate_text_is_what_the_cli_writes(tmp_path):
    a = wrenchcert.analyze(SEED, certificate=True)
    out = tmp_path / "cert.json"
    assert run_cli("analyze", SEED, "--certificate", out).returncode == 0
    assert a.certificate == out.read_text()
    assert wrenchcert.analyze(SEED).certificate is None


def test_as_python_values_repr():
    a = wrenchcert.analyze(SEED)
    assert repr(a) == "<wrenchcert.Analysis of 'seed square, force-controlled robot': stable, internal force never>"
    assert repr(a.z) == "ExactReal('sqrt(4489/129200)')"
    assert "facets=4" in repr(a.polyhedron)


def test_quality_matches_the_cli():
    # The seed's generator margin by hand (docs/derivations.md): 67/320.
    a = wrenchcert.analyze(SEED, quality=True)
    j = json.loads(a.to_json())
    assert j["quality"]["generator_margin"]["exact"] == "67/320"
    cli = run_cli("analyze", SEED, "--quality", "--json")
    assert cli.returncode == 0, cli.stderr
    assert a.to_json().encode() == cli.stdout
    assert json.loads(wrenchcert.analyze(SEED).to_json()).get("quality") is None
