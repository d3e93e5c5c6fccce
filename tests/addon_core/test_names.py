from core.names import PRIMITIVE_GROUP, primitive_names


def test_primitive_names_follow_the_solver_order():
    assert primitive_names(2, 1, 1) == ["sphere.000", "sphere.001", "edge.000", "triangle.000"]
    assert primitive_names(0, 0, 0) == []


def test_rig_groups_are_recognised_and_others_are_not():
    assert all(PRIMITIVE_GROUP.match(name) for name in primitive_names(3, 2, 2) + ["sphere.1000"])
    assert not any(PRIMITIVE_GROUP.match(name) for name in ["sphere", "sphere.00a", "Spine", "edge.001.L"])
