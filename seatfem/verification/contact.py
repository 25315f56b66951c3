"""Verification of the contact kernels: tangents, pressures, friction work, momentum.

Each problem builds a small contact by hand (no bodies): a master chain and a row of slave
nodes, placed by prescribed positions, so the contact force is compared with what the penalty
law and Coulomb's law say exactly. The system benchmarks (patch test, Hertz, sliding block,
incline) are in :mod:`seatfem.verification.contact_benchmarks`.
"""

from __future__ import annotations

import numpy as np

from seatfem.contact import PenaltyContact
from seatfem.verification.record import Record

PENALTY = 1.0e6  # Pa/m


def arc_scene(n_master: int = 21, n_slave: int = 7, radius: float = 1.0, friction: float = 0.5
              ) -> tuple[PenaltyContact, np.ndarray]:
    """A circular master arc (body inside the circle, bottom of it) over a row of slave nodes.

    Returns the contact and the reference points ``(n_master + n_slave, 2)``; the slave nodes are
    the last ``n_slave`` points, on y = 0 under the arc's lowest point (0, 0).
    """
    angle = np.linspace(-0.5 * np.pi - 0.6, -0.5 * np.pi + 0.6, n_master)  # counter-clockwise
    master = np.column_stack([radius * np.cos(angle), radius + radius * np.sin(angle)])
    slave = np.column_stack([np.linspace(-0.3, 0.3, n_slave), np.zeros(n_slave)])
    points = np.vstack([master, slave])
    edges = np.column_stack([np.arange(n_master - 1), np.arange(1, n_master)])
    slaves = np.arange(n_master, n_master + n_slave)
    # the FD checks below verify the consistent tangent, so no slip gets the secant matrix
    return PenaltyContact(slaves, edges, points, 1.0, PENALTY, friction,
                          slip_tangent="consistent"), points


def fd_tangent_error(contact, x: np.ndarray, state, step: float = 1.0e-7, dt: float = 0.0
                     ) -> float:
    """max |K − K_fd| / max |K| with central differences of ``contact.force`` (fixed ``state``).

    Only the dofs of the contact's nodes are perturbed (the others carry no force); ``dt`` is
    the increment passed to the contact (it matters with contact damping).
    """
    _, K, _ = contact.tangent(x, dt, state)
    nodes = np.unique(np.concatenate([contact.slave_nodes, np.ravel(contact.master_edges)]))
    dofs = (2 * nodes[:, None] + np.arange(2)).ravel()
    K = K.toarray()[np.ix_(dofs, dofs)]
    K_fd = np.zeros_like(K)
    for column, dof in enumerate(dofs):
        xp, xm = x.ravel().copy(), x.ravel().copy()
        xp[dof] += step
        xm[dof] -= step
        fp, _ = contact.force(xp.reshape(-1, 2), dt, state)
        fm, _ = contact.force(xm.reshape(-1, 2), dt, state)
        K_fd[:, column] = (fp.ravel()[dofs] - fm.ravel()[dofs]) / (2.0 * step)
    return float(np.abs(K - K_fd).max() / np.abs(K).max())


def _pressed_arc(shift: float, friction: float = 0.5):
    """Arc scene with the slaves pushed up into the arc, then slid by ``shift`` along x.

    Returns (contact, positions after the slide, state before the slide, trial state after).
    """
    contact, points = arc_scene(friction=friction)
    rng = np.random.default_rng(1)
    slaves = contact.slave_nodes
    x0 = points.copy()
    x0[slaves, 1] += 0.03 + rng.normal(scale=1.0e-3, size=slaves.size)
    _, before = contact.force(x0, 0.0, contact.initial_state())
    x1 = x0.copy()
    x1[slaves, 0] += shift
    n_master = contact.master_edges.shape[0] + 1
    x1[:n_master] += rng.normal(scale=1.0e-3, size=(n_master, 2))   # master moves and deforms
    _, after = contact.force(x1, 0.0, before)
    return contact, x1, before, after


def contact_tangent_stick():
    """Consistent tangent in stick on a curved master vs central differences (1e-6)."""
    contact, x, before, after = _pressed_arc(shift=1.0e-3)
    stuck = int(np.sum(after.status == 1))
    err = fd_tangent_error(contact, x, before)
    return Record("contact_tangent_stick", err, 0.0, 1.0e-6, error=err,
                  note=f"relative FD error of dF/dx, {stuck} nodes in stick on a 20-segment arc "
                       "(normal, stick and geometric terms)")


def contact_tangent_slip():
    """Consistent (unsymmetric) tangent in slip on a curved master vs central differences."""
    contact, x, before, after = _pressed_arc(shift=2.0e-2)
    slipping = int(np.sum(after.status == 2))
    err = fd_tangent_error(contact, x, before)
    return Record("contact_tangent_slip", err, 0.0, 1.0e-6, error=err,
                  note=f"relative FD error of dF/dx, {slipping} nodes slipping across segments")


def contact_tangent_concave_vertex():
    """Tangent of point-to-vertex pairs behind a concave corner vs central differences."""
    # a V-shaped valley: master body below, surface (−1, 1) → (0, 0) → (1, 1) has the body on
    # the left when walked right to left, so the edges run from (1, 1) to (−1, 1)
    points = np.array([[1.0, 1.0], [0.0, 0.0], [-1.0, 1.0], [0.02, -0.05], [-0.03, -0.04]])
    contact = PenaltyContact([3, 4], [[0, 1], [1, 2]], points, 1.0, PENALTY, 0.5,
                             slave_edges=[[3, 4]], warn_penetration=False)
    _, state = contact.force(points, 0.0, contact.initial_state())
    err = fd_tangent_error(contact, points, contact.initial_state())
    ok = np.all(state.gap < 0)
    return Record("contact_tangent_concave_vertex", err, 0.0, 1.0e-6, error=err if ok else np.inf,
                  note="two slave nodes in the fan behind a concave vertex (point-to-point pairs)")


def flat_master(n_master: int = 11, n_slave: int = 6, friction: float = 0.5, penalty=PENALTY):
    """A flat master on y = 0 (body below), x from −1 to 1, and slave nodes on it at |x| ≤ 0.5."""
    master = np.column_stack([np.linspace(1.0, -1.0, n_master), np.zeros(n_master)])
    slave = np.column_stack([np.linspace(-0.5, 0.5, n_slave), np.zeros(n_slave)])
    points = np.vstack([master, slave])
    edges = np.column_stack([np.arange(n_master - 1), np.arange(1, n_master)])
    slaves = np.arange(n_master, n_master + n_slave)
    return PenaltyContact(slaves, edges, points, 1.0, penalty, friction), points


def flat_pressure_is_penalty_times_penetration():
    """A prescribed penetration g into a flat master gives p = ε g exactly at every node."""
    contact, points = flat_master()
    x = points.copy()
    x[contact.slave_nodes, 1] -= 2.0e-3
    _, state = contact.force(x, 0.0, contact.initial_state())
    pressure = contact.report(x, state).pressure
    reference = PENALTY * 2.0e-3
    err = float(np.max(np.abs(pressure - reference)) / reference)
    return Record("flat_pressure_penalty_times_penetration", float(pressure.mean()), reference,
                  1.0e-12, error=err, unit="Pa", note="ε = 1e6 Pa/m, g = 2 mm, six slave nodes")


def total_force_is_pressure_times_area():
    """The total normal force of a uniform penetration is p × contact length × thickness."""
    contact, points = flat_master()
    x = points.copy()
    x[contact.slave_nodes, 1] -= 1.0e-3
    f, state = contact.force(x, 0.0, contact.initial_state())
    reference = PENALTY * 1.0e-3 * 1.0 * 1.0      # slave row is 1 m long, thickness 1 m
    return Record("flat_total_force", float(f[contact.slave_nodes, 1].sum()), reference, 1.0e-12,
                  unit="N", note="Σ slave forces = ε g × 1 m × 1 m (tributary lengths sum to 1 m)")


def friction_dissipation_is_mu_fn_slip():
    """Dragging pressed nodes a distance D dissipates μ F_N (D − F_T/k_T) exactly."""
    contact, points = flat_master(friction=0.3)
    x = points.copy()
    x[contact.slave_nodes, 1] -= 1.0e-3
    state = contact.initial_state()
    _, state = contact.force(x, 0.0, state)
    distance, n_steps = 0.2, 40
    for _ in range(n_steps):
        x[contact.slave_nodes, 0] += distance / n_steps
        _, state = contact.force(x, 0.0, state)
    F_N = contact.k_normal * 1.0e-3
    elastic = 0.3 * F_N / contact.k_tangent
    reference = float(np.sum(0.3 * F_N * (distance - elastic)))
    computed = contact.report(x, state).dissipation
    return Record("friction_dissipation", computed, reference, 1.0e-10, unit="J",
                  note="flat master, μ = 0.3, 1 mm penetration, slid 0.2 m in 40 increments")


def momentum_is_conserved():
    """Contact forces on a random deformed arc sum to zero and have zero moment (1e-12)."""
    contact, x, before, _ = _pressed_arc(shift=4.0e-3)
    f, _ = contact.force(x, 0.0, before)
    scale = np.abs(f).max()
    moment = float(np.sum(x[:, 0] * f[:, 1] - x[:, 1] * f[:, 0]))
    err = max(float(np.abs(f.sum(axis=0)).max()), abs(moment)) / scale
    return Record("contact_momentum", err, 0.0, 1.0e-12, error=err,
                  note="|Σf| and |Σ x × f| over the largest nodal force, friction active")


def penetration_is_inverse_to_penalty():
    """A node pressed by a fixed force P on a rigid flat master sinks P/(ε ℓ h): slope −1."""
    penetrations = []
    penalties = np.array([1.0e5, 1.0e6, 1.0e7])
    load = 50.0  # N, on every slave node
    for penalty in penalties:
        contact, points = flat_master(penalty=penalty)
        x = points.copy()
        slaves = contact.slave_nodes
        dofs = 2 * slaves + 1
        state = contact.initial_state()
        for _ in range(30):                      # Newton on f_contact(y) = P
            f, K, _ = contact.tangent(x, 0.0, state)
            residual = f.ravel()[dofs] - load
            if np.max(np.abs(residual)) < 1.0e-10 * load:
                break
            Kyy = K.toarray()[np.ix_(dofs, dofs)] if np.any(x[slaves, 1] < 0) else None
            step = (np.linalg.solve(Kyy, -residual) if Kyy is not None
                    else np.full(slaves.size, -1.0e-4))
            x[slaves, 1] += step
        penetrations.append(-x[slaves[2], 1])
    slope = np.polyfit(np.log(penalties), np.log(penetrations), 1)[0]
    return Record("penetration_inverse_to_penalty", slope, -1.0, 1.0e-9,
                  note="log-log slope of penetration vs ε for a 50 N node load (Newton on the "
                       "contact tangent)")


PROBLEMS = [contact_tangent_stick, contact_tangent_slip, contact_tangent_concave_vertex,
            flat_pressure_is_penalty_times_penetration, total_force_is_pressure_times_area,
            friction_dissipation_is_mu_fn_slip, momentum_is_conserved,
            penetration_is_inverse_to_penalty]


def damped_bounce_restitution():
    """A node dropped on a damped penalty spring leaves with the restitution of a clipped
    Kelvin–Voigt contact (0.1 %).

    One slave node of mass m hits a fixed flat master at 1 m/s with damping ζ of critical
    (:func:`critical_damping`). The penetration is ``x = (v0/ω_d) e^(−ζωt) sin(ω_d t)`` until the
    contact force ``k x + c ẋ`` falls to zero, which it does before the spring has recovered,
    at ``ω_d t* = π − atan(2ζ√(1−ζ²)/(1 − 2ζ²))`` (the contact may not pull); the node then
    flies off with ``e = −e^(−ζωt*) (cos ω_d t* − ζ/√(1−ζ²) sin ω_d t*)``, larger than the
    unclipped ``exp(−ζπ/√(1−ζ²))``. Central differences with 2000 steps per period; the
    backward-difference gap rate costs O(Δt).
    """
    from seatfem.contact.stiffness import critical_damping

    mass, zeta, penalty = 0.01, 0.2, 1.0e6
    points = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 0.0]])
    c = critical_damping(penalty, mass, ratio=zeta)          # tributary ℓ h = 1 m²
    contact = PenaltyContact([2], [[0, 1]], points, 1.0, penalty, 0.0, tributary=1.0, damping=c,
                             warn_penetration=False)
    period = 2.0 * np.pi * np.sqrt(mass / penalty)
    dt = period / 2000.0
    x, v = points.copy(), -1.0
    state = contact.initial_state()
    f, state = contact.force(x, dt, state)
    for _ in range(4000):
        v += dt * f[2, 1] / mass
        x[2, 1] += dt * v
        f, state = contact.force(x, dt, state)
        if x[2, 1] > 0.0:
            break
    root = np.sqrt(1.0 - zeta ** 2)
    phase = np.pi - np.arctan(2.0 * zeta * root / (1.0 - 2.0 * zeta ** 2))
    reference = -np.exp(-zeta * phase / root) * (np.cos(phase) - zeta / root * np.sin(phase))
    return Record("damped_bounce_restitution", v / 1.0, reference, 1.0e-3,
                  note=f"exit/entry speed of a damped penalty bounce, ζ = 0.2 (unclipped "
                       f"spring-dashpot would give {np.exp(-zeta * np.pi / root):.4f})")


PROBLEMS.append(damped_bounce_restitution)
