# Type stubs of the package wrenchcert (docs/python.md); the compiled classes
# are in _wrenchcert.pyi.
import os
from decimal import Decimal
from fractions import Fraction
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from ._errors import Error as Error, InputError as InputError, InternalError as InternalError
from ._errors import OutputError as OutputError, UsageError as UsageError
from ._exact import ExactReal as ExactReal
from ._wrenchcert import Analysis as Analysis, Case as Case, CheckResult as CheckResult
from ._wrenchcert import CrosscheckResult as CrosscheckResult, FixtureOutcome as FixtureOutcome
from ._wrenchcert import Limits as Limits, Polyhedron as Polyhedron

__version__: str
__all__: List[str]

# A number under the float rule: exact for int, Fraction, Decimal and
# numeric str; a float is its binary value unless decimals=k rounds it.
Number = Union[int, float, Fraction, Decimal, str, np.integer, np.floating]
Vector = Union[Sequence[Number], npt.ArrayLike]
Matrix = Union[Sequence[Sequence[Number]], npt.ArrayLike]
CaseSource = Union[Case, str, bytes, os.PathLike, Mapping[str, Any]]
LimitsLike = Union[Limits, Mapping[str, int], None]

def load_case(source: CaseSource, *, limits: LimitsLike = None, decimals: Optional[int] = None) -> Case: ...
def contacts_case(positions: Matrix, normals: Matrix, mu: Union[Number, Vector], *,
                  kinds: Union[str, Sequence[str], None] = None, edges: Union[int, Sequence[int], None] = None,
                  forces: Optional[Sequence[Optional[Vector]]] = None, com: Optional[Vector] = None,
                  weight: Optional[Number] = None, gravity: Optional[Vector] = None, inertia: Optional[Matrix] = None,
                  inertia_factor: Optional[Matrix] = None, reference_point: Optional[Vector] = None,
                  names: Optional[Sequence[str]] = None, pyramid: Optional[str] = None, name: Optional[str] = None,
                  decimals: Optional[int] = None, limits: LimitsLike = None) -> Case: ...
def matrix_case(W0: Matrix, W: Optional[Matrix] = None, Q_known: Optional[Vector] = None,
                inertia: Optional[Matrix] = None, *, inertia_factor: Optional[Matrix] = None,
                name: Optional[str] = None, decimals: Optional[int] = None, limits: LimitsLike = None) -> Case: ...
def analyze(case: CaseSource, *, quality: bool = False, certificate: bool = False, hull: str = "automatic",
            limits: LimitsLike = None) -> Analysis: ...
def check(certificate: Union[Analysis, str, bytes, os.PathLike, Mapping[str, Any]], *,
          case: Union[Case, str, os.PathLike, None] = None, limits: LimitsLike = None) -> CheckResult: ...
def crosscheck(case: CaseSource, tolerance: float = 1e-9, *, limits: LimitsLike = None) -> CrosscheckResult: ...

class FixtureReport:
    outcomes: List[FixtureOutcome]
    passed: int
    failed: int
    bad_input: int
    def __init__(self, outcomes: Sequence[FixtureOutcome]) -> None: ...
    @property
    def ok(self) -> bool: ...
    def __bool__(self) -> bool: ...
    def __len__(self) -> int: ...
    def __iter__(self) -> Iterator[FixtureOutcome]: ...

def verify_fixtures(path: Union[str, os.PathLike], *, limits: LimitsLike = None) -> FixtureReport: ...
