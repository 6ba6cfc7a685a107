# The project's top-level conftest.py: wrenchcert's pytest plugin provides
# the fixture wrenchcert_exact (docs/python.md#testing).
pytest_plugins = ["wrenchcert.testing"]
