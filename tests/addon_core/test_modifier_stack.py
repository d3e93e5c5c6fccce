from core.modifier_stack import leading_count_to_apply


def test_the_stack_is_applied_up_to_its_last_modifier_that_makes_vertices():
    assert leading_count_to_apply([]) == 0
    assert leading_count_to_apply(["DISPLACE", "SMOOTH"]) == 0  # deformers stay live
    assert leading_count_to_apply(["MIRROR"]) == 1
    assert leading_count_to_apply(["MIRROR", "SUBSURF"]) == 2
    assert leading_count_to_apply(["DISPLACE", "MIRROR", "LATTICE"]) == 2  # the lattice after it stays
