"""choose_fidelity: the rule's frequency ranges, targets, quick runs and bad input."""

import pytest

from seatfem.errors import InputError
from seatfem.study.fidelity import MESHES, Fidelity, _increments_for, choose_fidelity


def test_slow_drives_are_implicit_and_fast_ones_explicit():
    assert choose_fidelity(0.1).integrator == "implicit"
    assert choose_fidelity(1.0).integrator == "implicit"
    assert choose_fidelity(50.0).integrator == "explicit"


def test_implicit_choice_names_its_increments_and_explicit_none():
    slow, fast = choose_fidelity(1.0), choose_fidelity(50.0)
    assert isinstance(slow.increments_per_cycle, int) and slow.increments_per_cycle >= 1
    assert fast.increments_per_cycle is None


def test_choice_meets_the_target_it_was_given():
    for target in (0.02, 0.05, 0.2):
        for f in (0.1, 1.0, 10.0, 20.0, 30.0, 50.0):
            chosen = choose_fidelity(f, target=target)
            assert chosen.expected_error <= target
            assert chosen.reason.endswith(".") and chosen.reason.count(". ") == 0


def test_a_looser_target_never_costs_more():
    for f in (0.1, 1.0, 20.0, 50.0):
        tight, loose = choose_fidelity(f, target=0.02), choose_fidelity(f, target=0.2)
        assert loose.mesh_size_m >= tight.mesh_size_m
        assert loose.expected_wall_s <= tight.expected_wall_s


def test_the_choice_is_the_cheaper_of_the_two_methods_on_its_mesh():
    """At the chosen mesh, the other method would cost more per cycle."""
    for f in (0.1, 1.0, 10.0, 20.0, 30.0, 50.0):
        chosen = choose_fidelity(f)
        mesh = next(m for m in MESHES if m.size_m == chosen.mesh_size_m)
        if chosen.integrator == "implicit":
            assert mesh.implicit_cycle_s(chosen.increments_per_cycle) < mesh.explicit_cycle_s(f)
        else:
            n, _ = _increments_for(f, 0.02 - mesh.b_error)
            assert mesh.explicit_cycle_s(f) <= mesh.implicit_cycle_s(n)


def test_quick_uses_the_coarsest_mesh_whatever_the_target():
    coarsest = max(m.size_m for m in MESHES)
    for f in (0.1, 20.0, 50.0):
        chosen = choose_fidelity(f, quick=True, target=0.001)
        assert chosen.mesh_size_m == coarsest and "quick" in chosen.reason


def test_expected_wall_time_grows_with_cycles_and_the_choice_does_not_change():
    few, many = choose_fidelity(20.0, cycles=2), choose_fidelity(20.0, cycles=50)
    assert (few.integrator, few.mesh_size_m) == (many.integrator, many.mesh_size_m)
    assert few.expected_wall_s < many.expected_wall_s


def test_fidelity_is_frozen():
    with pytest.raises(AttributeError):
        choose_fidelity(1.0).integrator = "explicit"
    assert Fidelity("explicit", 0.01, None, "r.").expected_error is None


@pytest.mark.parametrize("kwargs, name", [
    ({"frequency_hz": 0.0}, "frequency_hz"), ({"frequency_hz": -1.0}, "frequency_hz"),
    ({"frequency_hz": float("nan")}, "frequency_hz"),
    ({"frequency_hz": 1.0, "target": 0.0}, "target"),
    ({"frequency_hz": 1.0, "target": 1.5}, "target"),
    ({"frequency_hz": 1.0, "cushion": "memory foam"}, "cushion"),
    ({"frequency_hz": 1.0, "cycles": -1}, "cycles"),
])
def test_bad_input_names_the_parameter(kwargs, name):
    with pytest.raises(InputError, match=f"^{name} = "):
        choose_fidelity(**kwargs)


def test_a_target_below_the_finest_measured_mesh_is_refused():
    with pytest.raises(InputError, match="^target = .*finest measured mesh"):
        choose_fidelity(20.0, target=1e-4)
