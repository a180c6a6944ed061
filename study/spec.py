"""What a study varies, the rules a sampled robot must obey, and the per-run sampling.

Run i draws its values from numpy generators seeded with SeedSequence(seed, spawn_key=(i, 0))
(the plant) and (i, 1) (the controller's nominal model when it is perturbed independently): the
children SeedSequence(seed).spawn(runs)[i].spawn(2) would give. So a run's values depend on the
study seed and its index only, never on the workers or the order in which they finish.
"""

from __future__ import annotations

import math
import re
from dataclasses import asdict, dataclass, field

import numpy as np

ROBOT = ("M", "m", "m_s", "R", "r", "L", "I_Bz", "I_Bx", "I_wx", "I_wz", "I_Sx", "I_Sz")
MOTORS = ("k_m", "k_b", "B_m", "J_m", "R_a", "n_gear")
INITIAL = ("beta", "xi", "theta", "psi", "theta_dot", "psi_dot", "beta_dot", "xi_dot")
DISTURBANCE = ("d_amplitude", "d_omega")
#: The experiment's set-up per loop: the plant's initial lean parameters, the disturbance, the
#: horizon. Unprefixed they apply to every loop; `fl.NAME` / `af.NAME` to that controller's loops.
SETUP = ("beta_0", "xi_0") + DISTURBANCE + ("stop",)
#: The controllers' parameters a study varies, under the loop's prefix (`fl.kp1`, `af.v_max`).
CONTROLLER_PARAMS = {"fl": ("kp1", "kd1", "kp2", "kd2", "torque_limit", "use_torque_limit"),
                     "af": ("kp1", "kd1", "kp2", "kd2", "gamma1", "gamma2", "v_max")}
BOOLEAN = {"use_torque_limit"}
#: The robot each controller's internal model has (--controller exact / independent pass these):
#: FL's model has no motors (torque strategy), AF's has them (its g1, g2 come from them).
CONTROLLER_MODEL = {"fl": ROBOT + ("g",), "af": ROBOT + ("g",) + MOTORS}
PREFIXED = tuple(f"{c}.{n}" for c, names in CONTROLLER_PARAMS.items() for n in names + SETUP)
GROUPS = {"robot": ROBOT, "motors": MOTORS, "initial": ("beta", "xi"), "disturbance": DISTURBANCE}
VARIABLE = ROBOT + ("g",) + MOTORS + INITIAL + DISTURBANCE + ("beta_0", "xi_0", "stop") + PREFIXED
CONTROLLER_MODES = ("nominal", "exact", "independent")
#: Communication steps a run may have: each run holds its trajectory (about 110 bytes a step).
MAX_STEPS = 10**6

_POSITIVE = {"M": "a mass", "m": "a mass", "m_s": "a mass", "R": "a length", "r": "a length",
             "L": "a length", "g": "gravity", "k_m": "the torque constant", "R_a": "R_a",
             "n_gear": "the gear ratio"}
_NON_NEGATIVE = {n: "an inertia" for n in ("I_Bz", "I_Bx", "I_wx", "I_wz", "I_Sx", "I_Sz", "J_m")}
_NON_NEGATIVE |= {"k_b": "the back-EMF constant", "B_m": "the motor friction", "d_omega": "a frequency"}
_NON_NEGATIVE |= {n: "a gain" for n in ("kp1", "kd1", "kp2", "kd2")}
_NON_NEGATIVE |= {"gamma1": "an adaptation gain", "gamma2": "an adaptation gain",
                  "torque_limit": "a torque limit", "v_max": "a voltage limit"}


def prefixed_nominal(plant: dict[str, float], controllers: dict[str, dict[str, float]]
                     ) -> dict[str, float]:
    """The nominal value of every `fl.NAME` / `af.NAME`: the experiment's value (its gains, lean,
    set-up and horizon, experiments/paper.json), else the FMU's start value. `controllers`: the
    start values of each controller FMU by model identifier."""
    from .configs import CONFIGS

    out = {}
    for cfg in CONFIGS.values():
        short = cfg.name.split("-")[0]
        sets = dict(cfg.plant_sets)
        for n in CONTROLLER_PARAMS[short]:
            out[f"{short}.{n}"] = float(dict(cfg.controller_sets).get(n, controllers[cfg.controller][n]))
        for n in SETUP:
            lean = {"beta_0": "beta", "xi_0": "xi"}.get(n, n)
            out[f"{short}.{n}"] = float(cfg.stop if n == "stop" else sets.get(lean, plant[n]))
    return out


def stall_torque(volts: float, motor: dict[str, float]) -> float:
    """The torque a motor of these parameters gives its wheel at standstill under `volts`:
    k_m i / n_gear with i = volts / R_a (docs/spec/motors.md: U = (k_m i - B_m omega) / n, omega =
    0, no back-EMF at standstill). The nominal motors at 50 V: 0.26 * 50 / (1.6 * 0.26) = 31.25 N m."""
    return motor["k_m"] * (volts / motor["R_a"]) / motor["n_gear"]


def base_name(name: str) -> tuple[str | None, str]:
    """("fl", "kp1") for "fl.kp1"; (None, "M") for "M"."""
    prefix, dot, base = name.partition(".")
    return (prefix, base) if dot else (None, name)


def loop_values(config: str, plant: dict[str, float], ctrl: dict[str, float],
                stop: float | None) -> tuple[dict[str, float], dict[str, float], float | None]:
    """A run's sampled values as loop `config` takes them: (plant values, controller values,
    horizon). Unprefixed set-up names apply to every loop, `fl.NAME` / `af.NAME` only to that
    controller's loops (and win over the unprefixed name); controller parameters go to the
    controller, `stop` is the horizon, everything else to the plant."""
    short = config.split("-")[0]
    pv, cv = {}, {n: v for n, v in ctrl.items() if n in CONTROLLER_MODEL[short]}
    for n, v in sorted(plant.items(), key=lambda kv: "." in kv[0]):  # prefixed ones last
        prefix, base = base_name(n)
        if prefix is not None and prefix != short:
            continue
        if prefix is not None and base in CONTROLLER_PARAMS[prefix]:
            cv[base] = bool(v) if base in BOOLEAN else v
        elif base == "stop":
            stop = v
        else:
            pv[base] = v
    return pv, cv, stop


class SpecError(ValueError):
    """A study that must not start; the message names the parameter."""


@dataclass(frozen=True)
class Dist:
    kind: str  # fixed, uniform, normal, list
    values: tuple[float, ...]  # fixed: (v,); uniform: (lo, hi); normal: (mean, sigma); list
    text: str = ""

    def support(self) -> tuple[float, float]:
        if self.kind == "normal":
            return (-math.inf, math.inf) if self.values[1] > 0 else (self.values[0],) * 2
        return min(self.values), max(self.values)

    def draw(self, rng: np.random.Generator) -> float:
        u = rng.random()  # one draw per parameter whatever the kind, so the streams line up
        if self.kind in ("fixed", "stall"):  # stall: resolved by StudySpec.sample
            return self.values[0]
        if self.kind == "uniform":
            lo, hi = self.values
            return float(lo + (hi - lo) * u)
        if self.kind == "list":
            return float(self.values[min(int(u * len(self.values)), len(self.values) - 1)])
        mean, sigma = self.values
        return float(mean + sigma * rng.standard_normal())


def _number(name: str, text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise SpecError(f"{name}: '{text}' is not a number") from None
    if not math.isfinite(v):
        raise SpecError(f"{name}: '{text}' is not a finite number")
    return v


FIXED = Dist("fixed", (0.0,))


def parse_dist(name: str, text: str, nominal: float) -> Dist:
    """uniform:10% (nominal +-10 %), uniform:LO,HI, normal:5% or normal:SIGMA (around the
    nominal value), list:A,B,C (one of them, equally likely), or a plain number."""
    text = text.strip()
    kind, _, arg = text.partition(":")
    kind = kind.strip().lower()
    if not arg:
        return Dist("fixed", (_number(name, text),), text)
    parts = [p.strip() for p in arg.split(",") if p.strip()]
    if not parts:
        raise SpecError(f"{name}: '{text}' has no values")

    def rel(p: str) -> float | None:
        m = re.fullmatch(r"([^%]+)%", p)
        return _number(name, m.group(1)) / 100 if m else None

    if kind == "uniform":
        if len(parts) == 1:
            f = rel(parts[0])
            if f is None:
                raise SpecError(f"{name}: '{text}': uniform takes P% or LO,HI")
            if f < 0:
                raise SpecError(f"{name}: '{text}': the spread cannot be negative")
            lo, hi = nominal * (1 - f), nominal * (1 + f)
            return Dist("uniform", (min(lo, hi), max(lo, hi)), text)
        if len(parts) != 2:
            raise SpecError(f"{name}: '{text}': uniform takes P% or LO,HI")
        lo, hi = _number(name, parts[0]), _number(name, parts[1])
        if lo > hi:
            raise SpecError(f"{name}: '{text}': LO > HI")
        return Dist("uniform", (lo, hi), text)
    if kind == "normal":
        if len(parts) != 1:
            raise SpecError(f"{name}: '{text}': normal takes SIGMA or P% (around the nominal value)")
        f = rel(parts[0])
        sigma = abs(nominal) * f if f is not None else _number(name, parts[0])
        if sigma < 0:
            raise SpecError(f"{name}: '{text}': sigma cannot be negative")
        return Dist("normal", (nominal, sigma), text)
    if kind == "list":
        return Dist("list", tuple(_number(name, p) for p in parts), text)
    if kind == "stall" and base_name(name)[1] == "torque_limit":
        volts = _number(name, parts[0]) if len(parts) == 1 else -1.0
        if volts <= 0:
            raise SpecError(f"{name}: '{text}': stall takes one voltage > 0 (stall:50)")
        return Dist("stall", (volts,), text)
    raise SpecError(f"{name}: unknown distribution '{kind}' (uniform, normal, list or a number"
                    + ("; stall:VOLTS for a torque limit" if base_name(name)[1] == "torque_limit"
                       else "") + ")")


@dataclass
class StudySpec:
    runs: int
    seed: int
    configs: list[str]
    nominal: dict[str, float]  # the plant FMU's start values of every VARIABLE
    vary: dict[str, str] = field(default_factory=dict)  # name -> distribution text
    levels: list[float] = field(default_factory=list)  # +-% on `perturb`, run i: levels[i % n]
    perturb: list[str] = field(default_factory=list)
    controller: str = "nominal"
    stop: float | None = None  # None: each experiment's own horizon
    step: float = 1e-3
    upright_deg: float = 1.0

    def to_json(self) -> dict:
        return asdict(self)

    # ----------------------------------------------------------------------------------------
    def varied_names(self) -> list[str]:
        return sorted(set(self.vary) | set(self.perturb))

    def dists(self, level: float | None) -> dict[str, Dist]:
        out = {n: parse_dist(n, t, self.nominal.get(n, math.nan)) for n, t in self.vary.items()}
        if level is not None:
            for n in self.perturb:
                out.setdefault(n, parse_dist(n, f"uniform:{level!r}%", self.nominal[n]))
        return out

    def level_of(self, run: int) -> float | None:
        return self.levels[run % len(self.levels)] if self.levels else None

    def sample(self, run: int) -> tuple[dict[str, float], dict[str, float]]:
        """(plant values, controller nominal values) of run `run`."""
        dists = self.dists(self.level_of(run))
        names = sorted(dists)
        plant_rng = np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=(run, 0)))
        plant = {n: dists[n].draw(plant_rng) for n in names}
        for n in names:
            if dists[n].kind == "stall":
                plant[n] = stall_torque(dists[n].values[0], self.nominal | plant)
        if self.controller == "nominal":
            ctrl = {}
        elif self.controller == "exact":
            ctrl = dict(plant)
        else:
            ctrl_rng = np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=(run, 1)))
            ctrl = {n: dists[n].draw(ctrl_rng) for n in names}
        return plant, ctrl

    # ----------------------------------------------------------------------------------------
    def validate(self) -> None:
        """Refuse, naming the parameter, anything that cannot run: unknown names, non-numbers,
        impossible ranges (checked on each distribution's support and on every drawn value)."""
        from .configs import CONFIGS

        if not _is_int(self.runs) or self.runs < 1:
            raise SpecError(f"--runs: {self.runs}: at least one run")
        if not _is_int(self.seed) or self.seed < 0:
            raise SpecError(f"--seed: {self.seed}: must be an integer >= 0")
        for option, v in (("--step", self.step), ("--stop", self.stop),
                          ("--upright-deg", self.upright_deg)):
            if v is not None and not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise SpecError(f"{option}: {v}: must be a finite number > 0")
        if self.stop is not None and self.stop < self.step:
            raise SpecError(f"--step {self.step} / --stop {self.stop}: need 0 < step <= stop")
        bad = [c for c in self.configs if c not in CONFIGS]
        if bad or not self.configs:
            raise SpecError(f"--configs: unknown {bad or 'empty'} (known: {', '.join(CONFIGS)})")
        twice = sorted({c for c in self.configs if self.configs.count(c) > 1})
        if twice:
            raise SpecError(f"--configs: {', '.join(twice)} given twice")
        longest = max(CONFIGS[c].stop for c in self.configs) if self.stop is None else self.stop
        _check_steps("--stop", longest, self.step)
        if self.controller not in CONTROLLER_MODES:
            raise SpecError(f"--controller: {self.controller} (one of {', '.join(CONTROLLER_MODES)})")
        for n in list(self.vary) + list(self.perturb):
            if n not in VARIABLE:
                raise SpecError(f"{n}: not a parameter the study can vary (known: {', '.join(VARIABLE)})")
            prefix = base_name(n)[0]
            if prefix is not None and not any(c.startswith(f"{prefix}-") for c in self.configs):
                raise SpecError(f"--vary {n}: no {prefix} loop in --configs {','.join(self.configs)}")
        for n, text in self.vary.items():
            if math.isnan(self.nominal.get(n, math.nan)) and "%" in text:
                raise SpecError(f"--vary {n}={text}: {n} has no single nominal value (the loops "
                                "differ): give LO,HI, a list or a number, or use fl.NAME / af.NAME")
        for p in self.levels:
            if not (0 <= p < 100):
                raise SpecError(f"--levels: {p}%: a level must be in [0, 100) %")
        consistent = any(CONFIGS[c].equations == 2 for c in self.configs)
        for level in sorted(set(self.levels)) or [None]:
            dists = self.dists(level)
            for n, d in dists.items():
                if d.kind != "normal":  # unbounded: checked on the values drawn below
                    _check_range(n, *d.support(), d.text, self.nominal, self.step)
            if consistent and "normal" not in (dists.get("r", FIXED).kind, dists.get("R", FIXED).kind):
                r = dists.get("r", Dist("fixed", (self.nominal["r"],)))
                R = dists.get("R", Dist("fixed", (self.nominal["R"],)))
                if r.support()[1] >= R.support()[0]:
                    raise SpecError(f"r, R: the consistent model needs r < R, but r reaches "
                                    f"{r.support()[1]:g} m and R goes down to {R.support()[0]:g} m")
        for run in range(self.runs):
            for values in self.sample(run):
                for n, v in values.items():
                    try:
                        _check_range(n, v, v, "drawn", self.nominal, self.step)
                    except SpecError as e:
                        raise SpecError(f"run {run}: {e}") from None
                full = self.nominal | values
                if consistent and full["r"] >= full["R"]:
                    raise SpecError(f"run {run}: r = {full['r']:g} m >= R = {full['R']:g} m: "
                                    "the consistent model needs r < R")


def _is_int(v) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, bool)


def _check_steps(what: str, stop: float, step: float) -> None:
    if round(stop / step) > MAX_STEPS:
        raise SpecError(f"--step {step:g} / {what} {stop:g}: {round(stop / step)} communication "
                        f"steps a run, at most {MAX_STEPS} (a run keeps its trajectory in memory)")


def _check_range(name: str, lo: float, hi: float, text: str, nominal: dict[str, float],
                 step: float = 1e-3) -> None:
    what = f"{name} = {text}" + (f" (range {lo:g} .. {hi:g})" if lo != hi else f" ({lo:g})")
    full, name = name, base_name(name)[1]
    if name in BOOLEAN:
        if not (lo in (0, 1) and hi in (0, 1)) or text.lower().startswith(("uniform", "normal")):
            raise SpecError(f"{what}: a Boolean switch takes 0 or 1 (a number or list:0,1)")
    if name == "stop":
        if lo < step:
            raise SpecError(f"{what}: the horizon must be >= the step ({step:g} s)")
        _check_steps(full, hi, step)
    if name in _POSITIVE and lo <= 0:
        raise SpecError(f"{what}: {_POSITIVE[name]} must be > 0")
    if name in _NON_NEGATIVE and lo < 0:
        raise SpecError(f"{what}: {_NON_NEGATIVE[name]} cannot be negative")
    if name in ("beta", "xi", "beta_0", "xi_0"):
        limit = nominal.get("fall_angle", math.pi / 2)
        if max(abs(lo), abs(hi)) >= limit:
            raise SpecError(f"{what}: the initial lean must stay below fall_angle = {limit:g} rad")
