"""Case JSON from Python data: the float rule, contacts_case, matrix_case.

Every case made in Python becomes the JSON text of docs/case-format.md and
is then read by the C++ case reader, exactly as a case file is: one path,
one set of checks, one set of error messages.  Only the conversion of
numbers is decided here (docs/python.md#numbers):

* int (numpy integers too), fractions.Fraction, decimal.Decimal: exact;
* str: passed on as written ("0.1", "-3/10"), read exactly by the case reader;
* float (numpy floats too): by default its exact binary value,
  Fraction(x) (0.1 is 3602879701896397/36028797018963968, not 1/10); with
  decimals=k, its shortest repr rounded to k decimals, half away from zero
  (0.1 -> "0.1" for any k >= 1; 2.675 -> "2.68" for k = 2);
* bool, NaN and infinities are refused.
"""

import json
import math
import numbers
from decimal import ROUND_HALF_UP, Context, Decimal
from fractions import Fraction

import numpy as np

__all__ = ["exact_number", "case_text_from_dict", "contacts_case_text", "matrix_case_text", "is_json_text"]


def _check_decimals(decimals):
    if decimals is None:
        return None
    if isinstance(decimals, bool) or not isinstance(decimals, numbers.Integral) or not 0 <= decimals <= 100:
        raise ValueError(f"decimals must be an integer in [0, 100] or None, got {decimals!r}")
    return int(decimals)


def exact_number(x, decimals=None, where="value"):
    """The JSON form (int or str) of one number under the float rule."""
    if isinstance(x, (bool, np.bool_)):
        raise TypeError(f"{where}: expected a number, got the bool {x!r}")
    if isinstance(x, numbers.Integral):
        return int(x)
    if isinstance(x, numbers.Rational):
        return str(Fraction(x))
    if isinstance(x, Decimal):
        if not x.is_finite():
            raise ValueError(f"{where}: {x!r} is not a finite number")
        return format(x, "f")
    if isinstance(x, str):
        return x
    if isinstance(x, numbers.Real):
        f = float(x)
        if not math.isfinite(f):
            raise ValueError(f"{where}: {x!r} is not a finite number")
        if decimals is None:
            return str(Fraction(f))
        d = Decimal(repr(f)).quantize(Decimal(1).scaleb(-decimals), rounding=ROUND_HALF_UP,
                                      context=Context(prec=400 + decimals))
        return format(d, "f")
    raise TypeError(f"{where}: expected a number (int, float, Fraction, Decimal or numeric str), "
                    f"got {type(x).__name__}")


def _as_list(x, where):
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, (str, bytes, dict)) or not hasattr(x, "__iter__"):
        raise TypeError(f"{where}: expected a sequence or array, got {type(x).__name__}")
    return list(x)


def _vector(v, decimals, where):
    return [exact_number(e, decimals, f"{where}[{i}]") for i, e in enumerate(_as_list(v, where))]


def _matrix(m, decimals, where):
    return [_vector(row, decimals, f"{where}[{i}]") for i, row in enumerate(_as_list(m, where))]


def _is_scalar(x):
    return isinstance(x, (numbers.Number, Decimal, str)) or (isinstance(x, np.ndarray) and x.ndim == 0)


def _scalar(x):
    return x.item() if isinstance(x, np.ndarray) else x


def _jsonable(value, decimals, where):
    """A dict/list tree with numbers converted by the float rule."""
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise TypeError(f"{where}: keys must be strings, got {k!r}")
            out[k] = _jsonable(v, decimals, f"{where}/{k}")
        return out
    if value is None or isinstance(value, (bool, np.bool_)):
        return None if value is None else bool(value)
    if isinstance(value, str):
        return value
    if isinstance(value, (np.ndarray, list, tuple)):
        items = value.tolist() if isinstance(value, np.ndarray) else value
        if not isinstance(items, list):  # a 0-d array
            return _jsonable(items, decimals, where)
        return [_jsonable(v, decimals, f"{where}/{i}") for i, v in enumerate(items)]
    return exact_number(value, decimals, where)


def _dump(doc):
    return json.dumps(doc, indent=2, ensure_ascii=False) + "\n"


def case_text_from_dict(doc, decimals=None):
    """The JSON text of a case given as a dict (numbers by the float rule)."""
    if not isinstance(doc, dict):
        raise TypeError(f"expected a dict, got {type(doc).__name__}")
    return _dump(_jsonable(doc, _check_decimals(decimals), ""))


def _per_contact(value, n, where):
    """A per-contact sequence of length n (None stays None)."""
    if value is None:
        return None
    items = _as_list(value, where)
    if len(items) != n:
        raise ValueError(f"{where}: expected one entry per contact ({n}), got {len(items)}")
    return items


def contacts_case_text(positions, normals, mu, *, kinds=None, edges=None, forces=None, com=None, weight=None,
                       gravity=None, inertia=None, inertia_factor=None, reference_point=None, names=None,
                       pyramid=None, name=None, decimals=None):
    """The JSON text of contacts_case's arguments (see wrenchcert.contacts_case)."""
    decimals = _check_decimals(decimals)
    shape = np.shape(positions) if isinstance(positions, np.ndarray) else None
    rows = _as_list(positions, "positions")
    if shape is not None and len(shape) == 2:
        d = shape[1]
    elif rows:
        d = len(_as_list(rows[0], "positions[0]"))
    else:
        raise ValueError("positions: no contact and no dimension; give an array of shape (0, 2) or (0, 3)")
    if d not in (2, 3):
        raise ValueError(f"positions: rows of 2 (planar) or 3 (spatial) coordinates, got {d}")
    n = len(rows)
    normal_rows = _per_contact(normals, n, "normals")
    doc = {}
    if name is not None:
        doc["name"] = str(name)
    doc["dimension"] = d
    obj = {}
    for key, value in (("center_of_mass", com), ("reference_point", reference_point),
                       ("gravity_direction", gravity)):
        if value is not None:
            obj[key] = _vector(value, decimals, key if key != "center_of_mass" else "com")
    if weight is not None:
        obj["weight"] = exact_number(_scalar(weight), decimals, "weight")
    if inertia is not None:
        obj["inertia"] = _matrix(inertia, decimals, "inertia")
    if inertia_factor is not None:
        obj["inertia_factor"] = _matrix(inertia_factor, decimals, "inertia_factor")
    if obj:
        doc["object"] = obj
    friction = {}
    mu_each = None
    if _is_scalar(mu):
        friction["mu"] = exact_number(_scalar(mu), decimals, "mu")
    else:
        mu_each = _per_contact(mu, n, "mu")
    edges_each = None
    if edges is not None:
        if _is_scalar(edges):
            friction["edges"] = exact_number(_scalar(edges), None, "edges")
        else:
            edges_each = _per_contact(edges, n, "edges")
    if pyramid is not None:
        friction["pyramid"] = pyramid
    if friction:
        doc["friction"] = friction
    force_each = _per_contact(forces, n, "forces")
    if isinstance(kinds, str):
        kinds = [kinds] * n
    kind_each = _per_contact(kinds, n, "kinds")
    name_each = _per_contact(names, n, "names")
    contacts = []
    for i in range(n):
        c = {}
        if name_each is not None:
            c["name"] = str(name_each[i])
        force = force_each[i] if force_each is not None else None
        if kind_each is not None:
            c["kind"] = kind_each[i]
        else:
            c["kind"] = "environment" if force is None else "force_controlled"
        c["position"] = _vector(rows[i], decimals, f"positions[{i}]")
        c["normal"] = _vector(normal_rows[i], decimals, f"normals[{i}]")
        if mu_each is not None:
            c["mu"] = exact_number(mu_each[i], decimals, f"mu[{i}]")
        if edges_each is not None:
            c["edges"] = exact_number(edges_each[i], None, f"edges[{i}]")
        if force is not None:
            c["force"] = _vector(force, decimals, f"forces[{i}]")
        contacts.append(c)
    doc["contacts"] = contacts
    return _dump(doc)


def matrix_case_text(W0, W=None, Q_known=None, inertia=None, *, inertia_factor=None, name=None, decimals=None):
    """The JSON text of matrix_case's arguments (see wrenchcert.matrix_case)."""
    decimals = _check_decimals(decimals)
    matrix = {"W0": _matrix(W0, decimals, "W0")}
    if W is not None:
        matrix["W"] = _matrix(W, decimals, "W")
    if Q_known is not None:
        matrix["Q_known"] = _vector(Q_known, decimals, "Q_known")
    if inertia is not None:
        matrix["inertia"] = _matrix(inertia, decimals, "inertia")
    if inertia_factor is not None:
        matrix["inertia_factor"] = _matrix(inertia_factor, decimals, "inertia_factor")
    doc = {}
    if name is not None:
        doc["name"] = str(name)
    doc["matrix"] = matrix
    return _dump(doc)


def is_json_text(source):
    """A str that holds JSON rather than naming a file."""
    return isinstance(source, str) and source.lstrip()[:1] in ("{", "[")
