"""One version everywhere; the type stubs cover the public API."""

import ast
import inspect
import pathlib
import runpy

import wrenchcert
import wrenchcert.testing
from conftest import SOURCE_DIR, run_cli

PACKAGE = pathlib.Path(wrenchcert.__file__).parent


def test_version_is_the_cmake_project_version():
    cli = run_cli("--version")
    assert cli.stdout.decode().strip() == f"wrenchcert {wrenchcert.__version__}"
    setup = runpy.run_path(str(SOURCE_DIR / "setup.py"), run_name="wrenchcert_setup")  # not __main__: no setup()
    assert setup["cmake_version"]() == wrenchcert.__version__


def test_the_package_carries_its_stubs():
    assert (PACKAGE / "py.typed").exists()
    for stub in ("__init__.pyi", "_wrenchcert.pyi"):
        assert (PACKAGE / stub).stat().st_size > 0


def stub_definitions(path):
    tree = ast.parse(path.read_text())
    out = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            out[node.name] = node
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            out[node.target.id] = node
        elif isinstance(node, ast.ImportFrom):
            for alias in node.names:
                out[alias.asname or alias.name] = node
    return out


def parameters(fn):
    """Parameter names and kinds of a function node of a stub."""
    a = fn.args
    return ([p.arg for p in a.posonlyargs + a.args], [p.arg for p in a.kwonlyargs])


def test_stubs_cover_the_public_api_with_the_same_signatures():
    stubs = stub_definitions(PACKAGE / "__init__.pyi")
    for name in wrenchcert.__all__:
        assert name in stubs, f"{name} is missing from __init__.pyi"
        obj = getattr(wrenchcert, name)
        if inspect.isfunction(obj):
            sig = inspect.signature(obj).parameters.values()
            positional = [p.name for p in sig if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
            keyword = [p.name for p in sig if p.kind == p.KEYWORD_ONLY]
            assert parameters(stubs[name]) == (positional, keyword), name
    testing = stub_definitions(PACKAGE / "testing.pyi")
    for name in wrenchcert.testing.__all__:
        assert name in testing, f"{name} is missing from testing.pyi"


def test_stubs_name_every_property_of_the_compiled_classes():
    stubs = stub_definitions(PACKAGE / "_wrenchcert.pyi")
    for cls in (wrenchcert.Case, wrenchcert.Analysis, wrenchcert.Polyhedron, wrenchcert.CheckResult,
                wrenchcert.CrosscheckResult, wrenchcert.FixtureOutcome, wrenchcert.Limits):
        assert cls.__name__ in stubs, cls.__name__
        members = {n.name if isinstance(n, (ast.FunctionDef, ast.ClassDef)) else n.target.id
                   for n in stubs[cls.__name__].body if isinstance(n, (ast.FunctionDef, ast.AnnAssign))}
        public = {n for n in dir(cls) if not n.startswith("_")}
        assert public <= members, f"{cls.__name__}: {sorted(public - members)} not in _wrenchcert.pyi"
