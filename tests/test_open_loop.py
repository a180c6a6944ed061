"""Open-loop runs through fmpy equal the same runs through the plant's Rust API
(export/unicycle-plant/examples/open_loop.rs), in both strategies and both models: same code, same inputs,
same communication points, so the trajectories agree to rounding (in fact bit for bit)."""

import pytest

from conftest import STATE_NAMES

T_END = 0.3
H = 1e-3
TILTED = dict(beta=0.05, xi=-0.04, theta_dot=0.5)

CASES = {
    # name: (actuation, inputs through fmpy, CLI of the example, extra parameters)
    "torque": (1, dict(T_theta=2.0, T_psi=-1.0), dict(u1=2.0, u2=-1.0), {}),
    "voltage": (2, dict(v1=3.0, v2=-2.0), dict(u1=3.0, u2=-2.0), dict(d_amplitude=1.0, d_omega=5.0)),
}


def fmpy_run(instance, actuation, model, inputs, params):
    p = instance("UnicyclePlant")
    p.initialize(actuation=actuation, equations=model, **params, **inputs, **TILTED)
    rows = [[0.0] + p.get_reals(STATE_NAMES)]
    t = 0.0
    for _ in range(round(T_END / H)):
        p.step_ok(t, H)
        t += H
        rows.append([t] + p.get_reals(STATE_NAMES))
    return rows


@pytest.mark.parametrize("model", [1, 2])
@pytest.mark.parametrize("strategy", list(CASES))
def test_fmpy_equals_rust(instance, rust_open_loop, strategy, model):
    actuation, inputs, cli, params = CASES[strategy]
    ours = fmpy_run(instance, actuation, model, inputs, params)
    rust = rust_open_loop(
        actuation=actuation, equations=model, t_end=T_END, h=H,
        beta0=TILTED["beta"], xi0=TILTED["xi"], theta_dot0=TILTED["theta_dot"],
        d_amplitude=params.get("d_amplitude", 0.0), d_omega=params.get("d_omega", 0.0), **cli,
    )
    assert len(rust) == len(ours) == 301
    worst = max(abs(a - b) for r, o in zip(rust, ours) for a, b in zip(r, o))
    print(f"{strategy}, model {model}: max |fmpy - rust| = {worst:.3g}")
    assert worst <= 1e-12, worst
    # The run is not trivial: the state moved well away from the start.
    assert abs(ours[-1][4] - ours[0][4]) > 0.05  # xi
    assert abs(ours[-1][1] - ours[0][1]) > 1e-3  # theta
    # The inputs were really applied: a run with other inputs ends elsewhere.
    other = {k: -v for k, v in inputs.items()}
    flipped = fmpy_run(instance, actuation, model, other, params)
    assert max(abs(a - b) for a, b in zip(flipped[-1][1:], ours[-1][1:])) > 1e-3
