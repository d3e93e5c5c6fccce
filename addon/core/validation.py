"""Valid ranges of the add-on's numeric properties, checked by the operators.

Blender's hard limits clamp a value without a word, so the properties carry soft limits (the
UI's sliders) and the operators refuse a value outside these ranges with a message naming the
property and its range.
"""
import math

RANGES = {  # property name -> (lowest, highest), None for no bound
    "spheres": (1, None),
    "sigma": (0.0, None),
    "enrichment": (0.0, 1.0),
    "max_influences": (1, 16),
    "boundary_resolution": (8, 256),
}


def _number(value):
    return f"{value:g}" if isinstance(value, float) else str(value)


def range_problem(name, value):
    """None if `value` is valid for property `name` (a key of RANGES), else the message, e.g.
    "sigma = -1 is out of range: it must be 0 or more"."""
    lowest, highest = RANGES[name]
    if isinstance(value, float) and not math.isfinite(value):
        valid = False
    else:
        valid = (lowest is None or value >= lowest) and (highest is None or value <= highest)
    if valid:
        return None
    if highest is None:
        allowed = f"{_number(lowest)} or more"
    elif lowest is None:
        allowed = f"{_number(highest)} or less"
    else:
        allowed = f"from {_number(lowest)} to {_number(highest)}"
    return f"{name} = {_number(value)} is out of range: it must be {allowed}"


def first_problem(values):
    """The message of the first invalid (name, value) pair of `values` (a dict), or None."""
    return next(filter(None, (range_problem(name, value) for name, value in values.items())), None)
