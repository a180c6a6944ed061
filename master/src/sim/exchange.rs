//! The values the master moves between FMUs and into result rows.
//!
//! Value references are resolved once, before the run, into one [`Port`] per FMU and type with
//! preallocated buffers, so a communication step allocates nothing. The three FMI types share
//! one generic implementation through [`Scalar`].

use crate::sim::{Plan, Slave, Status};
use crate::variables::{Value, VarType};

/// A failed get or set: the FMI function and its status.
pub type CallError = (&'static str, Status);

/// One FMI scalar type: how a slave gets and sets it, and where it lives in [`Ports`].
pub trait Scalar: Copy + Sized + Default {
    const GET: &'static str;
    const SET: &'static str;
    fn get<S: Slave>(slave: &mut S, vrs: &[u32], values: &mut [Self]) -> Status;
    fn set<S: Slave>(slave: &mut S, vrs: &[u32], values: &[Self]) -> Status;
    /// The buffer's value before the first read: the declared start, else zero.
    fn initial(start: Option<Value>) -> Self;
    fn value(self) -> Value;
    fn port(ports: &Ports) -> &Port<Self>;
    fn port_mut(ports: &mut Ports) -> &mut Port<Self>;
}

macro_rules! scalar {
    ($t:ty, $variant:ident, $field:ident, $get:ident, $set:ident, $get_name:literal, $set_name:literal) => {
        impl Scalar for $t {
            const GET: &'static str = $get_name;
            const SET: &'static str = $set_name;
            fn get<S: Slave>(slave: &mut S, vrs: &[u32], values: &mut [Self]) -> Status {
                slave.$get(vrs, values)
            }
            fn set<S: Slave>(slave: &mut S, vrs: &[u32], values: &[Self]) -> Status {
                slave.$set(vrs, values)
            }
            fn initial(start: Option<Value>) -> Self {
                match start {
                    Some(Value::$variant(x)) => x,
                    _ => <$t>::default(),
                }
            }
            fn value(self) -> Value {
                Value::$variant(self)
            }
            fn port(ports: &Ports) -> &Port<Self> {
                &ports.$field
            }
            fn port_mut(ports: &mut Ports) -> &mut Port<Self> {
                &mut ports.$field
            }
        }
    };
}

scalar!(
    f64,
    Real,
    real,
    get_real,
    set_real,
    "fmi2GetReal",
    "fmi2SetReal"
);
scalar!(
    i32,
    Integer,
    integer,
    get_integer,
    set_integer,
    "fmi2GetInteger",
    "fmi2SetInteger"
);
scalar!(
    bool,
    Boolean,
    boolean,
    get_boolean,
    set_boolean,
    "fmi2GetBoolean",
    "fmi2SetBoolean"
);

/// The variables of one type of one FMU that the master reads and sets.
#[derive(Debug, Clone)]
pub struct Port<T> {
    /// Read from the FMU: the connection sources first (read after every step), then the other
    /// result columns (read only when a row is written).
    read_vrs: Vec<u32>,
    linked: usize,
    /// Latest values, in `read_vrs` order.
    values: Vec<T>,
    /// Connected inputs: their vrs, each one's source (FMU, index into its `values`) and the
    /// buffer passed to the set call.
    feed_vrs: Vec<u32>,
    feed_sources: Vec<(usize, usize)>,
    feed_values: Vec<T>,
}

impl<T> Default for Port<T> {
    fn default() -> Self {
        Port {
            read_vrs: Vec::new(),
            linked: 0,
            values: Vec::new(),
            feed_vrs: Vec::new(),
            feed_sources: Vec::new(),
            feed_values: Vec::new(),
        }
    }
}

#[derive(Debug, Clone, Default)]
pub struct Ports {
    real: Port<f64>,
    integer: Port<i32>,
    boolean: Port<bool>,
}

/// Where a variable's latest value is kept: its type and index into that port's `values`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Slot {
    Real(usize),
    Integer(usize),
    Boolean(usize),
}

/// Every FMU's ports and the result columns as slots.
pub struct Exchange {
    ports: Vec<Ports>,
    columns: Vec<(usize, Slot)>,
}

fn add_read<T: Scalar>(port: &mut Port<T>, vr: u32, start: Option<Value>) -> usize {
    port.read_vrs.push(vr);
    port.values.push(T::initial(start));
    port.read_vrs.len() - 1
}

fn add_feed<T: Scalar>(port: &mut Port<T>, vr: u32, source: (usize, usize), start: Option<Value>) {
    port.feed_vrs.push(vr);
    port.feed_sources.push(source);
    port.feed_values.push(T::initial(start));
}

impl Exchange {
    pub fn new(plan: &Plan<'_>) -> Exchange {
        let mut ports = vec![Ports::default(); plan.fmus.len()];
        let mut slots: Vec<Vec<Option<Slot>>> =
            plan.fmus.iter().map(|f| vec![None; f.vars.len()]).collect();
        let mut place = |ports: &mut [Ports], f: usize, v: usize| {
            if slots[f][v].is_none() {
                let var = &plan.fmus[f].vars[v];
                let p = &mut ports[f];
                slots[f][v] = match var.ty {
                    VarType::Real => Some(Slot::Real(add_read(&mut p.real, var.vr, var.start))),
                    VarType::Integer => {
                        Some(Slot::Integer(add_read(&mut p.integer, var.vr, var.start)))
                    }
                    VarType::Boolean => {
                        Some(Slot::Boolean(add_read(&mut p.boolean, var.vr, var.start)))
                    }
                    VarType::Other => None,
                };
            }
            slots[f][v]
        };
        let sources: Vec<Option<Slot>> = plan
            .connections
            .iter()
            .map(|c| place(&mut ports, c.from_fmu, c.from_var))
            .collect();
        for p in &mut ports {
            p.real.linked = p.real.read_vrs.len();
            p.integer.linked = p.integer.read_vrs.len();
            p.boolean.linked = p.boolean.read_vrs.len();
        }
        let columns = plan
            .columns()
            .into_iter()
            .filter_map(|(f, v)| place(&mut ports, f, v).map(|s| (f, s)))
            .collect();
        for (c, source) in plan.connections.iter().zip(sources) {
            let var = &plan.fmus[c.to_fmu].vars[c.to_var];
            let p = &mut ports[c.to_fmu];
            match source {
                Some(Slot::Real(i)) => add_feed(&mut p.real, var.vr, (c.from_fmu, i), var.start),
                Some(Slot::Integer(i)) => {
                    add_feed(&mut p.integer, var.vr, (c.from_fmu, i), var.start)
                }
                Some(Slot::Boolean(i)) => {
                    add_feed(&mut p.boolean, var.vr, (c.from_fmu, i), var.start)
                }
                None => {}
            }
        }
        Exchange { ports, columns }
    }

    /// Read FMU f's connection sources, and with `all` every result column too.
    pub fn read<S: Slave>(&mut self, f: usize, slave: &mut S, all: bool) -> Result<(), CallError> {
        let p = &mut self.ports[f];
        read_port(&mut p.real, slave, all)?;
        read_port(&mut p.integer, slave, all)?;
        read_port(&mut p.boolean, slave, all)
    }

    /// Set FMU f's connected inputs from the latest values of their sources, or with `zero` to
    /// 0 / 0.0 / false (the `--connections-start zero` convention's first step).
    pub fn feed<S: Slave>(&mut self, f: usize, slave: &mut S, zero: bool) -> Result<(), CallError> {
        feed_port::<f64, S>(&mut self.ports, f, slave, zero)?;
        feed_port::<i32, S>(&mut self.ports, f, slave, zero)?;
        feed_port::<bool, S>(&mut self.ports, f, slave, zero)
    }

    /// The latest value of every result column, into `row`.
    pub fn row(&self, row: &mut Vec<Value>) {
        // Overwritten in place (no length bookkeeping per value once the row has its size).
        row.resize(self.columns.len(), Value::Boolean(false));
        for (value, &(f, slot)) in row.iter_mut().zip(&self.columns) {
            let p = &self.ports[f];
            *value = match slot {
                Slot::Real(i) => p.real.values[i].value(),
                Slot::Integer(i) => p.integer.values[i].value(),
                Slot::Boolean(i) => p.boolean.values[i].value(),
            };
        }
    }
}

fn read_port<T: Scalar, S: Slave>(
    port: &mut Port<T>,
    slave: &mut S,
    all: bool,
) -> Result<(), CallError> {
    let n = if all {
        port.read_vrs.len()
    } else {
        port.linked
    };
    if n == 0 {
        return Ok(());
    }
    let status = T::get(slave, &port.read_vrs[..n], &mut port.values[..n]);
    status.is_success().then_some(()).ok_or((T::GET, status))
}

fn feed_port<T: Scalar, S: Slave>(
    ports: &mut [Ports],
    f: usize,
    slave: &mut S,
    zero: bool,
) -> Result<(), CallError> {
    if T::port(&ports[f]).feed_vrs.is_empty() {
        return Ok(());
    }
    // Taken out for the gather (no allocation: an empty Vec is left behind and put back).
    let mut values = std::mem::take(&mut T::port_mut(&mut ports[f]).feed_values);
    for (x, &(src, i)) in values.iter_mut().zip(&T::port(&ports[f]).feed_sources) {
        *x = if zero {
            T::default()
        } else {
            T::port(&ports[src]).values[i]
        };
    }
    let port = T::port_mut(&mut ports[f]);
    let status = T::set(slave, &port.feed_vrs, &values);
    port.feed_values = values;
    status.is_success().then_some(()).ok_or((T::SET, status))
}
