"""Fault-injection FMUs and broken inputs for tests/test_bad_input*.py."""
