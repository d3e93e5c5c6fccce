"""What the module's tests expect of a call that must be refused."""


def value_error(call):
    """The message of the ValueError that `call()` raises; fails if it raises none."""
    try:
        call()
    except ValueError as error:
        return str(error)
    raise AssertionError("no ValueError")
