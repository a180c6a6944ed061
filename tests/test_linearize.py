"""scripts/linearize.py, the linearization command (docs/linearization.md):

- A and B against central differences of fmi2GetDerivatives at random points, both models and
  both strategies (the command's matrices come from fmi2GetDirectionalDerivative);
- A and B of the consistent model at upright, both strategies, and their eigenvalues, against the
  linearization derived here by hand from docs/spec/consistent-model.md and docs/spec/motors.md;
- the state rows of C are the identity, those of D zero;
- where the point is not an equilibrium (the printed model upright) the command says so, and its
  trim finds the equilibria there are and refuses what has none;
- every refusal: one line naming the option, the value and the rule, exit status 2.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO_ROOT, STATE_NAMES, fmu_path

SCRIPT = REPO_ROOT / "scripts" / "linearize.py"
STRATEGY_INPUTS = {1: ["T_theta", "T_psi"], 2: ["v1", "v2", "d1", "d2"]}
CASES = [(e, a) for e in (1, 2) for a in (1, 2)]


def run(*args: str):
    return subprocess.run([sys.executable, str(SCRIPT), "--fmu", str(fmu_path("UnicyclePlant")), *args],
                          capture_output=True, text=True, timeout=120)


def linearize(tmp_path, *args: str) -> dict:
    out = tmp_path / f"lin{len(list(tmp_path.iterdir()))}.json"
    res = run(*args, "--json", str(out))
    assert res.returncode == 0, res.stderr
    doc = json.loads(out.read_text())
    doc["stdout"] = res.stdout
    for k in "ABCD":
        doc[k] = np.array(doc[k])
    return doc


def assert_close(name, got, want, rel=1e-6):
    err = float(np.max(np.abs(got - want)))
    scale = max(1.0, float(np.max(np.abs(want))))
    assert err <= rel * scale, f"{name}: largest difference {err:.3g} (scale {scale:.3g})\n{got}\n{want}"


# ---------------------------------------------------------------------------------------------
# (a) against central differences of the derivatives

@pytest.mark.parametrize("equations,actuation", CASES)
def test_a_and_b_equal_central_differences_at_random_points(instance, tmp_path, equations, actuation):
    rng = np.random.default_rng(10 * equations + actuation)
    for _ in range(2):
        x = np.concatenate([rng.uniform(-np.pi, np.pi, 2), rng.uniform(-0.3, 0.3, 2), rng.uniform(-2, 2, 4)])
        u = {n: float(v) for n, v in zip(STRATEGY_INPUTS[actuation], rng.uniform(-3, 3, 4))}
        args = [f"--set=equations={equations}", f"--set=actuation={actuation}"]
        args += [f"--state={n}={float(v)!r}" for n, v in zip(STATE_NAMES, x)]
        args += [f"--input={n}={v!r}" for n, v in u.items()]
        doc = linearize(tmp_path, *args)
        assert doc["inputs"] == STRATEGY_INPUTS[actuation]

        fmu = instance("UnicyclePlant", model_exchange=True)
        fmu.me_initialize(equations=equations, actuation=actuation)
        fmu.set(**u)

        def f(xx, **inputs):
            fmu.set_states(xx)
            fmu.set(**{**u, **inputs})
            return np.array(fmu.derivatives())

        h = 1e-6
        a = np.column_stack([(f(x + h * e) - f(x - h * e)) / (2 * h) for e in np.eye(8)])
        b = np.column_stack([(f(x, **{n: u[n] + h}) - f(x, **{n: u[n] - h})) / (2 * h) for n in u])
        assert_close(f"A, equations={equations}, actuation={actuation}", doc["A"], a)
        assert_close(f"B, equations={equations}, actuation={actuation}", doc["B"], b)
        assert np.allclose(list(doc["derivatives"].values()), f(x), rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------------------------
# (b) the consistent model at upright, derived by hand

def upright_consistent(p: dict, actuation: int):
    """A and B of the consistent model at q = 0, q' = 0, zero input, from the spec's equations.

    docs/spec/consistent-model.md, "Equations of motion": M(q) q'' + h(q, q') = tau, tau = (T_theta,
    T_psi, -T_psi, -T_theta), order (theta, psi, beta, xi). Linearized at rest, h's velocity terms
    (quadratic in q') drop out and h ~ K q with K = dh/dq, so the accelerations are
    q'' = M(0)^-1 (tau - K q)."""
    m_w, m_b = p["M"] + 32 * p["m"], p["m_s"]          # "Assumptions": m_w = M + 32 m, m_b = m_s
    m_t, rho = m_w + m_b, p["R"] - p["r"]
    big_r, r, ell, g = p["R"], p["r"], p["L"], p["g"]
    h0 = m_w * rho + m_b * (rho + ell)                  # H(0)
    # The mass matrix at q = 0 (s = 0, c = 1); the inertias mapped by the table under "Kinematics".
    mass = np.zeros((4, 4))
    mass[0, 0] = p["I_Bz"] + m_t * big_r**2             # M_theta,theta
    mass[0, 3] = mass[3, 0] = m_b * big_r * ell          # M_theta,xi
    mass[1, 1] = p["I_wx"] + m_t * r**2                 # M_psi,psi
    mass[1, 2] = mass[2, 1] = r * h0                     # M_psi,beta (M_psi,xi ~ s_beta s_xi = 0)
    mass[2, 2] = p["I_Bx"] + p["I_Sz"] + m_w * rho**2 + m_b * (rho + ell) ** 2   # M_beta,beta
    mass[3, 3] = p["I_Sx"] + m_b * ell**2               # M_xi,xi
    # K = dh/dq at 0: h_beta = ... - g H(xi) s_beta, h_xi = ... - m_b g L s_xi c_beta.
    stiffness = np.diag([0.0, 0.0, -g * h0, -m_b * g * ell])
    torque_map = np.array([[1.0, 0], [0, 1], [0, -1], [-1, 0]])   # tau = B T
    damping = np.zeros((4, 4))
    input_map = torque_map
    if actuation == 2:
        # docs/spec/motors.md: consistent model W q' = (psi' - beta', theta' - xi'), P the swap,
        # omega = -W q'/n, i = (v - k_b omega - d)/R_a, U0 = (k_m i - B_m omega)/n, T0 = -P U0,
        # and (M + J_m/n^2 B P W) q'' = B T0 - h.
        n, swap = p["n_gear"], np.array([[0.0, 1], [1, 0]])
        w = np.array([[0.0, 1, -1, 0], [1, 0, 0, -1]])
        mass = mass + p["J_m"] / n**2 * torque_map @ swap @ w
        # dU0/dq' = (k_m k_b / R_a + B_m) W / n^2, so d(B T0)/dq' = -(...) B P W / n^2.
        damping = -(p["k_m"] * p["k_b"] / p["R_a"] + p["B_m"]) / n**2 * torque_map @ swap @ w
        du0_dv = p["k_m"] / (p["R_a"] * n) * np.eye(2)             # dU0/dv; dU0/dd = -dU0/dv
        dtau_dv = torque_map @ (-swap) @ du0_dv
        input_map = np.hstack([dtau_dv, -dtau_dv])                 # columns v1, v2, d1, d2
    inv = np.linalg.inv(mass)
    a = np.block([[np.zeros((4, 4)), np.eye(4)], [-inv @ stiffness, inv @ damping]])
    b = np.vstack([np.zeros((4, input_map.shape[1])), inv @ input_map])
    return a, b


@pytest.mark.parametrize("actuation", [1, 2])
def test_consistent_upright_equals_the_hand_derivation(fmus, tmp_path, actuation):
    plant = fmus["UnicyclePlant"]
    names = ("M", "m", "m_s", "R", "r", "L", "g", "I_Bz", "I_Bx", "I_wx", "I_Sx", "I_Sz",
             "k_m", "k_b", "B_m", "J_m", "R_a", "n_gear")
    p = {n: plant.start(n) for n in names}
    a, b = upright_consistent(p, actuation)
    doc = linearize(tmp_path, "--set", "equations=2", "--set", f"actuation={actuation}")
    assert doc["equilibrium"] and "equilibrium: der(x) = 0" in doc["stdout"]
    assert_close("A", doc["A"], a)
    assert_close("B", doc["B"], b)
    want = sorted(np.linalg.eigvals(a), key=lambda c: (-c.real, -c.imag))
    got = [complex(e["re"], e["im"]) for e in doc["eigenvalues"]]
    assert np.max(np.abs(np.array(got) - np.array(want))) <= 1e-6 * max(abs(w) for w in want), (got, want)
    # The spec's closed forms (consistent-model.md, "Properties"): pitch about 8.09, roll 4.75 /s.
    unstable = [e for e in doc["eigenvalues"] if e["unstable"]]
    assert [(e["mode"], round(e["re"], 2)) for e in unstable] == \
        ([("xi", 8.09), ("beta", 4.75)] if actuation == 1 else [("xi", 8.02), ("beta", 4.75)])
    assert unstable[0]["doubling_time"] == pytest.approx(math.log(2) / unstable[0]["re"])


# ---------------------------------------------------------------------------------------------
# (c) the state outputs

@pytest.mark.parametrize("equations,actuation", CASES)
def test_the_state_rows_of_c_are_the_identity(tmp_path, equations, actuation):
    doc = linearize(tmp_path, f"--set=equations={equations}", f"--set=actuation={actuation}",
                    "--state=beta=0.1", "--state=xi_dot=-0.4")
    assert doc["outputs"][:8] == list(STATE_NAMES)
    assert doc["outputs"][8:] == ["T_theta_applied", "T_psi_applied", "i1", "i2"]
    assert np.array_equal(doc["C"][:8], np.eye(8))
    assert not doc["D"][:8].any()
    if actuation == 1:  # the applied torques repeat the inputs
        assert np.array_equal(doc["D"][8:10], np.eye(2)) and not doc["C"][8:].any()


# ---------------------------------------------------------------------------------------------
# Not an equilibrium, and the trim

def test_the_printed_upright_is_not_an_equilibrium_and_says_so(tmp_path):
    doc = linearize(tmp_path)
    assert not doc["equilibrium"]
    assert doc["derivatives"]["der(xi_dot)"] == pytest.approx(-33.44, abs=0.01)
    assert "NOT AN EQUILIBRIUM" in doc["stdout"] and "trajectory through this point" in doc["stdout"]
    assert "cannot make all 4 accelerations 0" in doc["stdout"]


def test_trim_finds_the_printed_models_equilibria_in_theta(tmp_path):
    for start, want, n_unstable in (("1", math.pi / 2, 3), ("-1", -math.pi / 2, 0)):
        doc = linearize(tmp_path, "--trim", "theta", "--state", f"theta={start}")
        assert doc["equilibrium"], doc["stdout"]
        assert doc["state"]["theta"] == pytest.approx(want, abs=1e-9)
        assert sum(e["unstable"] for e in doc["eigenvalues"]) == n_unstable


def test_trim_of_the_lean_accelerations_with_the_torques(tmp_path):
    doc = linearize(tmp_path, "--trim", "T_theta,T_psi", "--trim-zero", "beta_dot,xi_dot")
    assert doc["trim"]["unknowns"]["T_theta"] == pytest.approx(-41.1498, abs=1e-4)
    assert abs(doc["derivatives"]["der(xi_dot)"]) < 1e-12 and not doc["equilibrium"]


def test_trim_without_a_solution_says_how_close_it_gets():
    res = run("--trim", "T_theta,T_psi")
    assert res.returncode == 1 and res.stdout == ""
    assert res.stderr.startswith("linearize.py: --trim T_theta,T_psi: no solution: 4 conditions"), res.stderr
    assert "(norm 2.9042, from 33.4514)" in res.stderr and len(res.stderr.splitlines()) == 1


# ---------------------------------------------------------------------------------------------
# (d) refusals

REFUSALS = [
    (["--state", "foo=1"], "--state foo=1: the FMU has no variable foo (states: theta, psi, beta, xi, "
                           "theta_dot, psi_dot, beta_dot, xi_dot)"),
    (["--state", "M=1"], "--state M=1: M is a parameter, not a state; give it with --set"),
    (["--state", "beta_0=1"], "--state beta_0=1: beta_0 is a parameter (the initial value of the state "
                              "beta), not a state; give it with --set"),
    (["--set", "beta=0.05"], "--set beta=0.05: beta is a state, not a parameter; give it with --state"),
    (["--input", "theta=1"], "--input theta=1: theta is a state, not an input; give it with --state"),
    (["--inputs", "v1,foo"], "--inputs v1,foo: the FMU has no variable foo (inputs: T_theta, T_psi, v1, "
                             "v2, d1, d2)"),
    (["--trim", "M"], "--trim M: M is a parameter, not a state or input; give it with --set"),
    (["--state", "beta=abc"], "--state beta=abc: not a number (a decimal number, or a multiple of pi "
                              "such as -pi/2)"),
    (["--state", "beta=nan"], "--state beta=nan: the value must be finite"),
    (["--state", "beta"], "--state beta: expected NAME=VALUE"),
    (["--state", "beta=1", "--state", "beta=2"], "--state beta=2: beta given twice (1.0 and 2.0)"),
    (["--set", "equations=2.5"], "--set equations=2.5: equations is an Integer parameter; give a whole number"),
    (["--set", "equations=3"], "--set equations=3: the FMU refused it: fmi2SetInteger: equations = 3 "
                               "refused: must lie in [1, 2]"),
    (["--set", "M=-1"], "--set M=-1: the FMU refused it: fmi2SetReal: M = -1 refused: must be > 0"),
    (["--set", "equations=2", "--set", "r=0.3"],
     "the parameters (equations=2, r=0.3) at initialization: the FMU refused it: initialization failed: "
     "equations = 2 needs r < R (the roller centre lies inside the wheel), got r = 0.3 m, R = 0.25 m"),
    (["--input", "T_theta=1e308", "--input", "T_psi=1e308"],
     "the operating point (T_theta=1e308, T_psi=1e308): the FMU refused it: fmi2GetDerivatives: the "
     "values at t = 0 cannot be computed: accelerations is not finite"),
    (["--trim-zero", "xi_dot"], "--trim-zero xi_dot: only with --trim (the unknowns to solve for)"),
    (["--bogus"], "unrecognized arguments: --bogus"),
]


@pytest.mark.parametrize("args,message", REFUSALS, ids=[" ".join(a) for a, _ in REFUSALS])
def test_refusals_are_one_line_with_status_2(args, message):
    res = run(*args)
    assert (res.returncode, res.stdout, res.stderr) == (2, "", f"linearize.py: error: {message}\n")


def test_a_missing_fmu_and_an_existing_json_file_are_refused(tmp_path):
    missing = tmp_path / "UnicyclePlant.fmu"
    res = subprocess.run([sys.executable, str(SCRIPT), "--fmu", str(missing)], capture_output=True, text=True)
    assert (res.returncode, res.stderr) == (2, f"linearize.py: error: --fmu {missing}: no such file (build it "
                                               f"with `cargo run --release -p fmu-pack`)\n")
    kept = tmp_path / "kept.json"
    kept.write_text("user data")
    res = run("--json", str(kept))
    assert (res.returncode, res.stderr) == (2, f"linearize.py: error: --json {kept}: the file exists; this "
                                               f"command writes only new files\n")
    assert kept.read_text() == "user data"
