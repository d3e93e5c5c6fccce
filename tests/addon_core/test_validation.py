import pytest

from core.validation import first_problem, range_problem


@pytest.mark.parametrize("name, value, message", [
    ("spheres", 0, "spheres = 0 is out of range: it must be 1 or more"),
    ("sigma", -1.0, "sigma = -1 is out of range: it must be 0 or more"),
    ("sigma", float("nan"), "sigma = nan is out of range: it must be 0 or more"),
    ("enrichment", 1.5, "enrichment = 1.5 is out of range: it must be from 0 to 1"),
    ("max_influences", 17, "max_influences = 17 is out of range: it must be from 1 to 16"),
    ("boundary_resolution", 4, "boundary_resolution = 4 is out of range: it must be from 8 to 256"),
])
def test_out_of_range_values_are_named_with_their_range(name, value, message):
    assert range_problem(name, value) == message


@pytest.mark.parametrize("name, value", [("spheres", 1), ("sigma", 0.0), ("enrichment", 1.0),
                                         ("max_influences", 16), ("boundary_resolution", 8)])
def test_the_bounds_themselves_are_valid(name, value):
    assert range_problem(name, value) is None


def test_first_problem_reports_the_first_bad_value():
    assert first_problem({"spheres": 10, "sigma": -2.0, "enrichment": 3.0}).startswith("sigma = -2")
    assert first_problem({"spheres": 10, "sigma": 1.0}) is None
