//! Shared helpers of the conformance tests: where the built FMU libraries are, their variables
//! (read from the model description each library reports about itself), a tiny XML tree, a
//! seeded PRNG and a few driving shortcuts. The tests call the FMUs only through their C ABI,
//! via [`fmu_loader::Fmi2Api`]; this crate contains no unsafe code.
#![forbid(unsafe_code)]

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};

mod valgrind;
pub use valgrind::{memcheck, no_definite_leak, VALGRIND};
pub mod me;
pub mod phase;
mod xml;

pub use xml::{parse_xml, Element};

pub use fmu_loader::{
    stray_log_messages, Callbacks, EventInfo, Fmi2Api, FmuState, Instance, InstantiateArgs,
    LogRecord, LogSink, Status, StepEnd, FMI2_FUNCTIONS,
};

/// (modelIdentifier, library base name) of every FMU of the project.
pub const FMUS: [(&str, &str); 3] = [
    ("UnicyclePlant", "unicycle_plant"),
    ("FeedbackLinearization", "feedback_linearization"),
    ("AdaptiveFuzzy", "adaptive_fuzzy"),
];

/// The Cargo workspace root (two levels above this crate).
pub fn workspace_root() -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.parent()
        .and_then(|p| p.parent())
        .map(PathBuf::from)
        .expect("tests/conformance lies two levels below the workspace root")
}

/// target/release/lib<name>.so of an FMU (or in $UNICYCLE_FMU_LIB_DIR); panics with the build
/// hint if it is missing.
pub fn library_path(model_identifier: &str) -> PathBuf {
    let (_, lib) = FMUS
        .iter()
        .find(|(id, _)| *id == model_identifier)
        .unwrap_or_else(|| panic!("unknown FMU {model_identifier}"));
    // UNICYCLE_FMU_LIB_DIR points the suite at other builds (e.g. of an older commit, to check
    // that a new test fails there).
    let dir = std::env::var_os("UNICYCLE_FMU_LIB_DIR")
        .map_or_else(|| workspace_root().join("target/release"), PathBuf::from);
    let path = dir.join(format!("lib{lib}.so"));
    assert!(
        path.is_file(),
        "{} is missing: run cargo run --release -p fmu-pack first",
        path.display()
    );
    path
}

/// The loaded library of an FMU (loaded once per process and kept loaded).
pub fn api(model_identifier: &str) -> Arc<Fmi2Api> {
    static CACHE: OnceLock<Mutex<HashMap<String, Arc<Fmi2Api>>>> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    let mut cache = cache.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(a) = cache.get(model_identifier) {
        return Arc::clone(a);
    }
    let path = library_path(model_identifier);
    let a = Fmi2Api::load(&path)
        .unwrap_or_else(|e| panic!("{e} (run cargo run --release -p fmu-pack first)"));
    assert_eq!(a.model_identifier(), model_identifier, "{}", path.display());
    cache.insert(model_identifier.to_string(), Arc::clone(&a));
    a
}

// ------------------------------------------------------------------------------------------------
// Variables

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Clone, Debug)]
pub struct Var {
    /// 1-based position in ModelVariables.
    pub index: usize,
    pub name: String,
    pub vr: u32,
    pub ty: Type,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub start: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For a derivative: the 1-based index of its state (the `derivative` attribute).
    pub derivative: Option<usize>,
}

impl Var {
    pub fn start_real(&self) -> f64 {
        self.start
            .as_deref()
            .expect("start")
            .parse()
            .expect("Real start")
    }
    pub fn start_integer(&self) -> i32 {
        self.start
            .as_deref()
            .expect("start")
            .parse()
            .expect("Integer start")
    }
    pub fn start_boolean(&self) -> bool {
        matches!(self.start.as_deref(), Some("true" | "1"))
    }
    /// The `initial` in effect (the attribute, or the standard's default for the combination
    /// this project uses).
    pub fn effective_initial(&self) -> Option<&str> {
        match (self.initial.as_deref(), self.causality.as_str()) {
            (Some(i), _) => Some(i),
            (None, "input" | "independent") => None,
            (None, "parameter") => Some("exact"),
            (None, "output" | "local") => Some("calculated"),
            (None, _) => None,
        }
    }
    pub fn is_output(&self) -> bool {
        self.causality == "output"
    }
    /// An output whose start value is a guess the FMU replaces in initialization.
    pub fn is_approx_output(&self) -> bool {
        self.is_output() && self.effective_initial() == Some("approx")
    }
    /// FMI 2.0 CS: settable in state Instantiated.
    pub fn settable_instantiated(&self) -> bool {
        self.variability != "constant"
            && (matches!(self.effective_initial(), Some("exact" | "approx"))
                || self.causality == "input")
    }
    /// FMI 2.0 CS: settable in InitializationMode.
    pub fn settable_initialization(&self) -> bool {
        self.variability != "constant"
            && (self.effective_initial() == Some("exact") || self.causality == "input")
    }
    /// FMI 2.0 CS: settable in StepComplete.
    pub fn settable_stepping(&self) -> bool {
        self.causality == "input"
            || (self.causality == "parameter" && self.variability == "tunable")
    }
}

/// The values of one fmi2Set<Type> call (Booleans as raw fmi2Boolean integers, so that values
/// other than 0 and 1 can be sent).
#[derive(Clone, PartialEq)]
pub enum SetValues {
    Real(Vec<f64>),
    Integer(Vec<i32>),
    Boolean(Vec<i32>),
}

impl std::fmt::Debug for SetValues {
    /// The values alone, as a list.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SetValues::Real(v) => v.fmt(f),
            SetValues::Integer(v) | SetValues::Boolean(v) => v.fmt(f),
        }
    }
}

impl SetValues {
    /// The FMI function that sets these values.
    pub fn function(&self) -> &'static str {
        match self {
            SetValues::Real(_) => "fmi2SetReal",
            SetValues::Integer(_) => "fmi2SetInteger",
            SetValues::Boolean(_) => "fmi2SetBoolean",
        }
    }

    /// The raw call with `vr` (None = NULL) and `n`; `null_values`: a NULL value array.
    pub fn set_raw(
        &self,
        inst: &Instance,
        vr: Option<&[u32]>,
        n: usize,
        null_values: bool,
    ) -> Status {
        let keep = !null_values;
        match self {
            SetValues::Real(v) => inst.set_real_raw(vr, n, keep.then_some(&v[..])),
            SetValues::Integer(v) => inst.set_integer_raw(vr, n, keep.then_some(&v[..])),
            SetValues::Boolean(v) => inst.set_boolean_raw(vr, n, keep.then_some(&v[..])),
        }
    }
}

/// The variables of a model description, in ModelVariables order.
#[derive(Clone, Debug)]
pub struct Vars {
    pub list: Vec<Var>,
}

impl Vars {
    pub fn from_xml(xml: &str) -> Self {
        let root = parse_xml(xml).expect("well-formed model description");
        let mv = root.child("ModelVariables").expect("ModelVariables");
        let mut list = Vec::new();
        for (i, sv) in mv.children_named("ScalarVariable").enumerate() {
            let elem = sv.children.first().expect("a type element");
            let ty = match elem.name.as_str() {
                "Real" => Type::Real,
                "Integer" => Type::Integer,
                "Boolean" => Type::Boolean,
                "String" => Type::String,
                other => panic!("unexpected type element {other}"),
            };
            let num = |k: &str| elem.attr(k).map(|v| v.parse::<f64>().expect("number"));
            list.push(Var {
                index: i + 1,
                name: sv.attr("name").expect("name").to_string(),
                vr: sv
                    .attr("valueReference")
                    .expect("valueReference")
                    .parse()
                    .expect("vr"),
                ty,
                causality: sv.attr("causality").unwrap_or("local").to_string(),
                variability: sv.attr("variability").unwrap_or("continuous").to_string(),
                initial: sv.attr("initial").map(str::to_string),
                start: elem.attr("start").map(str::to_string),
                min: num("min"),
                max: num("max"),
                derivative: elem.attr("derivative").map(|d| d.parse().expect("index")),
            });
        }
        Self { list }
    }

    /// The variables of a loaded library.
    pub fn of(api: &Fmi2Api) -> Self {
        Self::from_xml(api.model_description())
    }

    pub fn get(&self, name: &str) -> &Var {
        self.list
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.get(name).vr
    }

    /// Whether the FMU computes the value of `vr` from others (FMI 2.0: a derivative, or an
    /// output that is not a continuous state), so that a read of it after a set computes first.
    pub fn computed(&self, vr: u32) -> bool {
        let Some(v) = self.by_vr(vr) else {
            return false;
        };
        let is_state = self.list.iter().any(|w| w.derivative == Some(v.index));
        v.derivative.is_some() || (v.causality == "output" && !is_state)
    }

    pub fn by_vr(&self, vr: u32) -> Option<&Var> {
        self.list.iter().find(|v| v.vr == vr)
    }

    /// Value references of the Real outputs, in order.
    pub fn real_outputs(&self) -> Vec<u32> {
        self.list
            .iter()
            .filter(|v| v.is_output() && v.ty == Type::Real)
            .map(|v| v.vr)
            .collect()
    }

    /// A value reference that no variable has.
    pub fn unknown_vr(&self) -> u32 {
        self.list.iter().map(|v| v.vr).max().unwrap_or(0) + 1
    }
}

// ------------------------------------------------------------------------------------------------
// PRNG

/// xorshift64* with a fixed seed: reproducible sequences without a rand dependency.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        // splitmix64 of the seed, so that small seeds give unrelated streams; never 0.
        let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        Self((z ^ (z >> 31)) | 1)
    }

    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform in 0..n (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

// ------------------------------------------------------------------------------------------------
// Driving shortcuts

/// A co-simulation instance with the right GUID and a fresh recording logger.
pub fn instantiate(api: &Arc<Fmi2Api>, name: &str) -> Instance {
    let sink = LogSink::new();
    api.instantiate_default(name, &sink).unwrap_or_else(|| {
        panic!(
            "fmi2Instantiate({name}) returned NULL: {:?}",
            sink.records()
        )
    })
}

/// Asserts a status, with the instance's recent log messages in the failure message.
#[track_caller]
pub fn expect(inst: &Instance, got: Status, want: Status, what: &str) {
    if got != want {
        let log = inst.log().map(|s| s.records()).unwrap_or_default();
        let tail: Vec<_> = log.iter().rev().take(6).rev().collect();
        panic!("{what}: got {got:?}, expected {want:?}; last log messages: {tail:#?}");
    }
}

/// fmi2SetFMUstate with `state`, asserting fmi2OK (`what` names the call in a failure).
#[track_caller]
pub fn restore(inst: &Instance, state: &Option<FmuState>, what: &str) {
    let state = state.as_ref().expect("a state to restore");
    expect(inst, inst.set_fmu_state(state), Status::Ok, what);
}

/// fmi2DeSerializeFMUstate of `bytes` into a new state, then [`restore`] of it, both asserting
/// fmi2OK (`what` names the pair in a failure); the new state, for the caller to free.
#[track_caller]
pub fn restore_serialized(inst: &Instance, bytes: &[u8], what: &str) -> Option<FmuState> {
    let (s, state) = inst.deserialize_fmu_state(bytes);
    expect(
        inst,
        s,
        Status::Ok,
        &format!("{what}: fmi2DeSerializeFMUstate"),
    );
    restore(inst, &state, &format!("{what}: fmi2SetFMUstate"));
    state
}

/// setupExperiment(start, stop) + enter initialization, asserting fmi2OK.
#[track_caller]
pub fn enter_initialization_over(inst: &Instance, start: f64, stop: Option<f64>) {
    expect(
        inst,
        inst.setup_experiment(None, start, stop),
        Status::Ok,
        "fmi2SetupExperiment",
    );
    expect(
        inst,
        inst.enter_initialization_mode(),
        Status::Ok,
        "fmi2EnterInitializationMode",
    );
}

/// setupExperiment(start 0) + enter initialization, asserting fmi2OK.
#[track_caller]
pub fn enter_initialization(inst: &Instance) {
    enter_initialization_over(inst, 0.0, None);
}

/// setupExperiment(start, stop) + enter + exit initialization, asserting fmi2OK.
#[track_caller]
pub fn initialize_over(inst: &Instance, start: f64, stop: Option<f64>) {
    enter_initialization_over(inst, start, stop);
    expect(
        inst,
        inst.exit_initialization_mode(),
        Status::Ok,
        "fmi2ExitInitializationMode",
    );
}

/// setupExperiment(start 0) + enter + exit initialization, asserting fmi2OK.
#[track_caller]
pub fn initialize(inst: &Instance) {
    initialize_over(inst, 0.0, None);
}

/// The plant set away from upright before initialization (beta = 0.05, xi = -0.03 rad), so that
/// its state moves in the first steps; other FMUs are left as they are.
#[track_caller]
pub fn lean_if_plant(id: &str, inst: &Instance, vars: &Vars) {
    if id == "UnicyclePlant" {
        let vr = [vars.vr("beta"), vars.vr("xi")];
        expect(
            inst,
            inst.set_real(&vr, &[0.05, -0.03]),
            Status::Ok,
            "set initial beta, xi",
        );
    }
}

/// fmi2FreeFMUstate of `state`, asserted fmi2OK.
#[track_caller]
pub fn free_state(inst: &Instance, state: &mut Option<FmuState>) {
    expect(
        inst,
        inst.free_fmu_state(state),
        Status::Ok,
        "fmi2FreeFMUstate",
    );
}

/// The library of one FMU and its variables.
pub fn api_and_vars(model_identifier: &str) -> (Arc<Fmi2Api>, Vars) {
    let api = api(model_identifier);
    let vars = Vars::of(&api);
    (api, vars)
}

/// The variables of `model_identifier` and an instance of it named `name` ([`instantiate`]).
pub fn vars_and_instance(model_identifier: &str, name: &str) -> (Vars, Instance) {
    let (api, vars) = api_and_vars(model_identifier);
    let inst = instantiate(&api, name);
    (vars, inst)
}

/// [`vars_and_instance`], initialized ([`initialize`]).
pub fn initialized_instance(model_identifier: &str, name: &str) -> (Vars, Instance) {
    let (vars, inst) = vars_and_instance(model_identifier, name);
    initialize(&inst);
    (vars, inst)
}

/// A new FMU state of `inst` (fmi2GetFMUstate asserted fmi2OK).
#[track_caller]
pub fn new_state(inst: &Instance) -> FmuState {
    let mut state = None;
    expect(
        inst,
        inst.get_fmu_state(&mut state),
        Status::Ok,
        "fmi2GetFMUstate",
    );
    state.expect("fmi2GetFMUstate gave no state")
}

/// Asserts that the instance's logger saw no rule violation and that no message in the process
/// went to an unknown componentEnvironment.
#[track_caller]
pub fn assert_log_clean(inst: &Instance) {
    if let Some(sink) = inst.log() {
        let v = sink.violations();
        assert!(v.is_empty(), "logger rule violations: {v:#?}");
        for r in sink.records() {
            assert!(!r.category.is_empty(), "empty category: {r:?}");
        }
    }
    let strays = stray_log_messages();
    assert!(
        strays.is_empty(),
        "messages with a foreign componentEnvironment: {strays:#?}"
    );
}

/// Bit patterns of a slice of reals (for bit-identical comparisons that treat NaN sanely).
pub fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|x| x.to_bits()).collect()
}

/// The Real inputs of a model, in order.
pub fn real_inputs(vars: &Vars) -> Vec<u32> {
    vars.list
        .iter()
        .filter(|v| v.causality == "input" && v.ty == Type::Real)
        .map(|v| v.vr)
        .collect()
}

/// A smooth test signal for input number `k` at time `t` (amplitude 0.1, distinct per input).
pub fn input_signal(k: usize, t: f64) -> f64 {
    0.1 * ((k as f64 + 1.0) * 3.0 * t + k as f64).sin()
}

/// `n` steps of size `h` from `t0`: before each step every input of `inputs` is set to
/// [`input_signal`] at the step's start; after it the outputs are read. Returns the output bit
/// patterns per step.
#[track_caller]
pub fn run_steps(
    inst: &Instance,
    inputs: &[u32],
    outputs: &[u32],
    t0: f64,
    h: f64,
    n: usize,
) -> Vec<Vec<u64>> {
    let mut t = t0;
    let mut rows = Vec::with_capacity(n);
    for _ in 0..n {
        let u: Vec<f64> = (0..inputs.len()).map(|k| input_signal(k, t)).collect();
        expect(
            inst,
            inst.set_real(inputs, &u),
            Status::Ok,
            "fmi2SetReal(inputs)",
        );
        expect(
            inst,
            inst.do_step(t, h, false),
            Status::Ok,
            &format!("fmi2DoStep({t}, {h})"),
        );
        t += h;
        rows.push(bits(
            &inst
                .reals(outputs)
                .unwrap_or_else(|s| panic!("fmi2GetReal(outputs): {s:?}")),
        ));
    }
    rows
}

/// Whether some output takes more than one value over the rows (so equality means something).
pub fn varies(rows: &[Vec<u64>]) -> bool {
    rows.iter().any(|r| r != &rows[0])
}
