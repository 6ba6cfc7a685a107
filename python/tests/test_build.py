"""contacts_case, matrix_case, dicts: the float rule and one path with case files."""

import json
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest

import wrenchcert
from wrenchcert._build import exact_number
from conftest import SOURCE_DIR, run_cli

# The seed (docs/theory.md §8): floor at (0, -1), wall at (-1, 0), a
# force-controlled robot at (1, 1/2) pushing with 3/10 N along -x; mu = 1/4,
# weight 1, gravity -y, M = I.
SEED_P = [[0, -1], [-1, 0], [1, 0.5]]
SEED_N = [[0, 1], [1, 0], [-1, 0]]


def seed(**kw):
    args = dict(kinds=["environment", "environment", "force_controlled"], weight=1, gravity=(0, -1))
    args.update(kw)
    forces = args.pop("forces", [None, None, ["-3/10", 0]])
    return wrenchcert.contacts_case(np.array(SEED_P), np.array(SEED_N), args.pop("mu", Fraction(1, 4)),
                                    forces=forces, **args)


def test_seed_through_contacts_case():
    a = wrenchcert.analyze(seed())
    assert a.verdict == "stable"
    assert a.z.squared == Fraction(4489, 129200)
    assert a.z1 == Fraction(67, 340)
    assert a.internal_force == "never"


def test_seed_from_floats_with_decimals():
    # -0.3 and 0.25 as floats; decimals=2 makes -0.3 mean 3/10 as written.
    a = wrenchcert.analyze(seed(mu=0.25, forces=[None, None, np.array([-0.3, 0.0])], decimals=2))
    assert a.z.squared == Fraction(4489, 129200)
    assert a.z1 == Fraction(67, 340)


def test_seed_from_plain_floats_is_the_binary_values():
    # Without decimals the float -0.3 is its binary value, not -3/10: a different case.
    c = seed(forces=[None, None, [-0.3, 0.0]])
    assert str(Fraction(-0.3)) in c.text
    a = wrenchcert.analyze(c)
    assert a.verdict == "stable"
    assert a.z.squared != Fraction(4489, 129200)


def test_float_rule():
    assert Fraction(0.1) != Fraction(1, 10)
    assert exact_number(0.1) == str(Fraction(0.1)) == "3602879701896397/36028797018963968"
    assert exact_number(0.1, decimals=1) == "0.1"
    assert exact_number(0.1, decimals=3) == "0.100"
    assert exact_number(2.675, decimals=2) == "2.68"  # repr "2.675", half away from zero (round() says 2.67)
    assert exact_number(-2.675, decimals=2) == "-2.68"
    assert exact_number(0.5) == "1/2" and exact_number(3.0) == "3"
    assert exact_number(np.float32(0.5)) == "1/2"
    assert exact_number(np.float32(0.1)) == str(Fraction(float(np.float32(0.1))))
    assert exact_number(7) == 7 and exact_number(np.int64(-7)) == -7
    assert exact_number(10 ** 30) == 10 ** 30
    assert exact_number(Fraction(-3, 10)) == "-3/10"
    assert exact_number(Decimal("0.1")) == "0.1"
    assert exact_number(Decimal("0.1"), decimals=0) == "0.1"  # decimals rounds floats only
    assert exact_number("0.1", decimals=0) == "0.1"
    for bad in (float("nan"), float("inf"), -float("inf"), Decimal("NaN")):
        with pytest.raises(ValueError, match="not a finite number"):
            exact_number(bad)
    with pytest.raises(TypeError, match="bool"):
        exact_number(True)
    with pytest.raises(ValueError, match="decimals must be"):
        wrenchcert.contacts_case([[0, 0]], [[0, 1]], 0.5, decimals=-1)


def test_float_rule_reaches_the_model():
    def mu_of(case):
        return json.loads(wrenchcert.analyze(case).to_json())["model"]["contacts"][0]["mu"]

    floor = dict(positions=[[-1, -1], [1, -1]], normals=[[0, 1], [0, 1]], weight=1)
    assert mu_of(wrenchcert.contacts_case(mu=0.1, **floor)) == "3602879701896397/36028797018963968"
    assert mu_of(wrenchcert.contacts_case(mu=0.1, decimals=1, **floor)) == "1/10"
    assert mu_of(wrenchcert.contacts_case(mu="0.1", **floor)) == "1/10"
    assert mu_of(wrenchcert.contacts_case(mu=Fraction(1, 10), **floor)) == "1/10"
    assert mu_of(wrenchcert.load_case({"dimension": 2, "friction": {"mu": 0.1},
                                       "contacts": [{"kind": "environment", "position": [0, 0], "normal": [0, 1]}]})) \
        == "3602879701896397/36028797018963968"
    assert mu_of(wrenchcert.load_case({"dimension": 2, "friction": {"mu": 0.1},
                                       "contacts": [{"kind": "environment", "position": [0, 0], "normal": [0, 1]}]},
                                      decimals=1)) == "1/10"


def test_python_case_and_file_case_are_one_path(tmp_path):
    # docs/derivations.md#planar_box_on_floor_friction: z^2 = 1/5, z1 = 1/2, 4 facets.
    c = wrenchcert.contacts_case(np.array([[-1.0, -1.0], [1.0, -1.0]]), np.array([[0.0, 1.0], [0.0, 1.0]]), 0.5,
                                 weight=1, gravity=[0, -1], com=[0, 0], names=["floor_left", "floor_right"],
                                 name="planar box on floor with friction")
    a = wrenchcert.analyze(c)
    assert a.z.squared == Fraction(1, 5) and a.z1 == Fraction(1, 2) and len(a.polyhedron) == 4
    # The same case as a file: the CLI's report is the Python one but for the source.
    saved = tmp_path / "box.json"
    saved.write_text(c.text)
    cli = run_cli("analyze", saved, "--json")
    assert cli.returncode == 0, cli.stderr
    from_python = json.loads(a.to_json())
    from_file = json.loads(cli.stdout)
    assert from_python["case"].pop("source") == "<contacts_case>"
    assert from_file["case"].pop("source") == str(saved)
    assert from_python == from_file
    # And the hand-written file of the same case gives the same model and results.
    hand = json.loads(wrenchcert.analyze(SOURCE_DIR / "cases/planar_box_on_floor_friction.json").to_json())
    for key in ("model", "polyhedron", "stability", "internal_force"):
        assert from_python[key] == hand[key]


def test_spatial_and_per_contact_arguments():
    # A cube of side 2 held by four fingers all round (cases/spatial_four_finger_force_closure.json).
    file_case = wrenchcert.load_case(SOURCE_DIR / "cases/spatial_four_finger_force_closure.json")
    doc = json.loads(file_case.text)
    contacts = doc["contacts"]
    c = wrenchcert.contacts_case([k["position"] for k in contacts], [k["normal"] for k in contacts],
                                 [k.get("mu", doc["friction"]["mu"]) for k in contacts],
                                 kinds=[k["kind"] for k in contacts], edges=doc["friction"].get("edges"),
                                 names=[k["name"] for k in contacts], weight=doc["object"]["weight"],
                                 gravity=doc["object"]["gravity_direction"], com=doc["object"]["center_of_mass"])
    a, b = wrenchcert.analyze(c), wrenchcert.analyze(file_case)
    assert a.verdict == b.verdict == "stable" and a.z == b.z and a.z.is_infinite
    assert json.loads(a.to_json())["model"] == json.loads(b.to_json())["model"]


def test_argument_shapes():
    with pytest.raises(ValueError, match="rows of 2 .* or 3"):
        wrenchcert.contacts_case([[0, 0, 0, 0]], [[0, 0, 0, 1]], 0.5)
    with pytest.raises(ValueError, match="normals: expected one entry per contact"):
        wrenchcert.contacts_case([[0, 0], [1, 0]], [[0, 1]], 0.5)
    with pytest.raises(ValueError, match="no contact and no dimension"):
        wrenchcert.contacts_case([], [], 0.5)
    empty = wrenchcert.contacts_case(np.zeros((0, 3)), np.zeros((0, 3)), 0.5, weight=1)
    assert empty.dimension == 3 and empty.contacts == []
    # A bad value is the case reader's error, with the pointer into the JSON built.
    with pytest.raises(wrenchcert.InputError) as e:
        wrenchcert.contacts_case([[0, 0], [1, 0]], [[0, 1], [0, 0]], 0.5)
    assert e.value.path == "<contacts_case>" and e.value.pointer == "/contacts/1/normal"
    with pytest.raises(wrenchcert.InputError) as e:
        wrenchcert.contacts_case([[0, 0]], [[0, 1]], -0.5)
    assert e.value.pointer == "/friction/mu"
    with pytest.raises(wrenchcert.InputError) as e:
        wrenchcert.contacts_case([[0, 0]], [[0, 1]], [0.5], kinds="environment", forces=[[0, 1]])
    assert e.value.pointer == "/contacts/0" and "force_controlled contacts only" in e.value.message


def test_matrix_case_seed():
    # The seed's floor and wall columns (times 4) as W0 = W, Q_known = q (docs/theory.md §8.5).
    W0 = np.array([[-1, 1, 4, 4], [4, 4, 1, -1], [-1, 1, -1, 1]])
    a = wrenchcert.analyze(wrenchcert.matrix_case(W0, W=W0, Q_known=["-3/10", -1, "3/20"]))
    assert a.z.squared == Fraction(4489, 129200) and a.z1 == Fraction(67, 340)
    assert a.internal_force == "never"
    only_w0 = wrenchcert.analyze(wrenchcert.matrix_case(W0, name="W0 only"))
    assert only_w0.verdict is None and only_w0.internal_force == "never"
    assert only_w0.case.name == "W0 only" and only_w0.case.mode == "matrix"
    with pytest.raises(wrenchcert.InputError) as e:
        wrenchcert.matrix_case(W0, W=W0, Q_known=[0, 0])
    assert e.value.pointer == "/matrix/Q_known"


def test_fraction_object_arrays_and_text_round_trip():
    P = np.array([[Fraction(-1), Fraction(-1)], [Fraction(1), Fraction(-1)]], dtype=object)
    c = wrenchcert.contacts_case(P, [[0, 1], [0, 1]], "1/2", weight=1)
    again = wrenchcert.load_case(c.text)
    assert wrenchcert.analyze(again).z.squared == wrenchcert.analyze(c).z.squared == Fraction(1, 5)
