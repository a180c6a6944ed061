//! The values the master moves between FMUs and into result rows.
//!
//! Value references are resolved once, before the run, into one [`Store`] per FMI type: the
//! latest values of every FMU in one flat buffer, and per FMU the vrs it is read from and fed
//! through, with preallocated buffers. A communication step allocates nothing, and passing a
//! value on is one indexed copy. The three FMI types share one generic implementation through
//! [`Scalar`].

use crate::sim::{Plan, Slave, Status};
use crate::variables::{Value, VarType};

/// A failed get or set: the FMI function and its status.
pub type CallError = (&'static str, Status);

/// One FMI scalar type: how a slave gets and sets it.
pub trait Scalar: Copy + Sized + Default {
    const GET: &'static str;
    const SET: &'static str;
    fn get<S: Slave>(slave: &mut S, vrs: &[u32], values: &mut [Self]) -> Status;
    fn set<S: Slave>(slave: &mut S, vrs: &[u32], values: &[Self]) -> Status;
    /// The buffer's value before the first read: the declared start, else zero.
    fn initial(start: Option<Value>) -> Self;
    fn value(self) -> Value;
}

macro_rules! scalar {
    ($t:ty, $variant:ident, $get:ident, $set:ident, $get_name:literal, $set_name:literal) => {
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
        }
    };
}

scalar!(f64, Real, get_real, set_real, "fmi2GetReal", "fmi2SetReal");
scalar!(
    i32,
    Integer,
    get_integer,
    set_integer,
    "fmi2GetInteger",
    "fmi2SetInteger"
);
scalar!(
    bool,
    Boolean,
    get_boolean,
    set_boolean,
    "fmi2GetBoolean",
    "fmi2SetBoolean"
);

/// What the master reads from one FMU in one type: the connection sources first (read after
/// every step), then the other result columns (read only when a row is written); their latest
/// values are `values[start..start + vrs.len()]` of the type's [`Store`].
#[derive(Debug, Clone, Default)]
struct Reads {
    vrs: Vec<u32>,
    linked: usize,
    start: usize,
}

/// One FMU's connected inputs of one type: their vrs, each one's source (an index into the
/// store's `values`) and the buffer passed to the set call.
#[derive(Debug, Clone)]
struct Feeds<T> {
    vrs: Vec<u32>,
    sources: Vec<usize>,
    values: Vec<T>,
}

impl<T> Default for Feeds<T> {
    fn default() -> Self {
        Feeds {
            vrs: Vec::new(),
            sources: Vec::new(),
            values: Vec::new(),
        }
    }
}

/// Every FMU's variables of one type that the master reads and sets.
#[derive(Debug, Clone)]
pub struct Store<T> {
    values: Vec<T>,
    reads: Vec<Reads>,
    feeds: Vec<Feeds<T>>,
}

impl<T: Scalar> Store<T> {
    /// From each FMU's reads as (vr, start value) in order, the first `linked[f]` of them the
    /// connection sources.
    fn new(reads: Vec<Vec<(u32, Option<Value>)>>, linked: &[usize]) -> Self {
        let mut store = Store {
            values: Vec::new(),
            reads: Vec::new(),
            feeds: vec![Feeds::default(); reads.len()],
        };
        for (f, list) in reads.into_iter().enumerate() {
            store.reads.push(Reads {
                vrs: list.iter().map(|&(vr, _)| vr).collect(),
                linked: linked[f],
                start: store.values.len(),
            });
            store
                .values
                .extend(list.into_iter().map(|(_, start)| T::initial(start)));
        }
        store
    }

    fn index(&self, f: usize, local: usize) -> usize {
        self.reads[f].start + local
    }

    fn add_feed(&mut self, f: usize, vr: u32, source: usize, start: Option<Value>) {
        let feeds = &mut self.feeds[f];
        feeds.vrs.push(vr);
        feeds.sources.push(source);
        feeds.values.push(T::initial(start));
    }

    #[inline(always)]
    fn read<S: Slave>(&mut self, f: usize, slave: &mut S, all: bool) -> Result<(), CallError> {
        let reads = &self.reads[f];
        let n = if all { reads.vrs.len() } else { reads.linked };
        if n == 0 {
            return Ok(());
        }
        let values = &mut self.values[reads.start..reads.start + n];
        let status = T::get(slave, &reads.vrs[..n], values);
        status.is_success().then_some(()).ok_or((T::GET, status))
    }

    #[inline(always)]
    fn feed<S: Slave>(&mut self, f: usize, slave: &mut S, zero: bool) -> Result<(), CallError> {
        let feeds = &mut self.feeds[f];
        if feeds.vrs.is_empty() {
            return Ok(());
        }
        if zero {
            feeds.values.fill(T::default());
        } else {
            for (x, &i) in feeds.values.iter_mut().zip(&feeds.sources) {
                *x = self.values[i];
            }
        }
        let status = T::set(slave, &feeds.vrs, &feeds.values);
        status.is_success().then_some(()).ok_or((T::SET, status))
    }
}

/// Where a variable's latest value is kept: its type and index into that store's `values`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Slot {
    Real(usize),
    Integer(usize),
    Boolean(usize),
}

/// Every type's store and the result columns as slots.
pub struct Exchange {
    real: Store<f64>,
    integer: Store<i32>,
    boolean: Store<bool>,
    columns: Vec<Slot>,
    /// Per FMU: whether it has Integer or Boolean connection sources, and connected inputs;
    /// most FMUs exchange Reals only, and a step then skips the other two stores.
    discrete: Vec<Discrete>,
}

#[derive(Debug, Clone, Copy, Default)]
struct Discrete {
    linked: bool,
    fed: bool,
}

/// Each FMU's reads of one type while the plan is resolved: (vr, start value), in order.
type ReadLists = Vec<Vec<(u32, Option<Value>)>>;

impl Exchange {
    pub fn new(plan: &Plan<'_>) -> Exchange {
        let n = plan.fmus.len();
        // First each FMU's reads per type, by position in its own list (connection sources
        // first); the flat indices follow once every list is complete.
        let mut lists: [ReadLists; 3] = std::array::from_fn(|_| vec![Vec::new(); n]);
        let mut local: Vec<Vec<Option<(usize, usize)>>> =
            plan.fmus.iter().map(|f| vec![None; f.vars.len()]).collect();
        let mut place = |lists: &mut [ReadLists; 3], f: usize, v: usize| {
            if local[f][v].is_none() {
                let var = &plan.fmus[f].vars[v];
                let ty = match var.ty {
                    VarType::Real => 0,
                    VarType::Integer => 1,
                    VarType::Boolean => 2,
                    VarType::Other => return None,
                };
                lists[ty][f].push((var.vr, var.start));
                local[f][v] = Some((ty, lists[ty][f].len() - 1));
            }
            local[f][v]
        };
        let sources: Vec<Option<(usize, usize)>> = plan
            .connections
            .iter()
            .map(|c| place(&mut lists, c.from_fmu, c.from_var))
            .collect();
        let linked: [Vec<usize>; 3] =
            std::array::from_fn(|ty| lists[ty].iter().map(Vec::len).collect());
        let columns: Vec<(usize, (usize, usize))> = plan
            .columns()
            .into_iter()
            .filter_map(|(f, v)| place(&mut lists, f, v).map(|s| (f, s)))
            .collect();
        let [real, integer, boolean] = lists;
        let mut ex = Exchange {
            real: Store::new(real, &linked[0]),
            integer: Store::new(integer, &linked[1]),
            boolean: Store::new(boolean, &linked[2]),
            columns: Vec::new(),
            discrete: Vec::new(),
        };
        let slot = |ex: &Exchange, f: usize, (ty, i): (usize, usize)| match ty {
            0 => Slot::Real(ex.real.index(f, i)),
            1 => Slot::Integer(ex.integer.index(f, i)),
            _ => Slot::Boolean(ex.boolean.index(f, i)),
        };
        ex.columns = columns.into_iter().map(|(f, s)| slot(&ex, f, s)).collect();
        for (c, source) in plan.connections.iter().zip(sources) {
            let var = &plan.fmus[c.to_fmu].vars[c.to_var];
            let (to, vr, start) = (c.to_fmu, var.vr, var.start);
            match source.map(|s| slot(&ex, c.from_fmu, s)) {
                Some(Slot::Real(i)) => ex.real.add_feed(to, vr, i, start),
                Some(Slot::Integer(i)) => ex.integer.add_feed(to, vr, i, start),
                Some(Slot::Boolean(i)) => ex.boolean.add_feed(to, vr, i, start),
                None => {}
            }
        }
        ex.discrete = (0..n)
            .map(|f| Discrete {
                linked: ex.integer.reads[f].linked + ex.boolean.reads[f].linked > 0,
                fed: !(ex.integer.feeds[f].vrs.is_empty() && ex.boolean.feeds[f].vrs.is_empty()),
            })
            .collect();
        ex
    }

    /// Read FMU f's connection sources, and with `all` every result column too.
    #[inline(always)]
    pub fn read<S: Slave>(&mut self, f: usize, slave: &mut S, all: bool) -> Result<(), CallError> {
        self.real.read(f, slave, all)?;
        if all || self.discrete[f].linked {
            self.integer.read(f, slave, all)?;
            self.boolean.read(f, slave, all)?;
        }
        Ok(())
    }

    /// Set FMU f's connected inputs from the latest values of their sources, or with `zero` to
    /// 0 / 0.0 / false (the `--connections-start zero` convention's first step).
    #[inline(always)]
    pub fn feed<S: Slave>(&mut self, f: usize, slave: &mut S, zero: bool) -> Result<(), CallError> {
        self.real.feed(f, slave, zero)?;
        if self.discrete[f].fed {
            self.integer.feed(f, slave, zero)?;
            self.boolean.feed(f, slave, zero)?;
        }
        Ok(())
    }

    /// The latest value of every result column, into `row`.
    pub fn row(&self, row: &mut Vec<Value>) {
        // Overwritten in place (no length bookkeeping per value once the row has its size).
        row.resize(self.columns.len(), Value::Boolean(false));
        for (value, &slot) in row.iter_mut().zip(&self.columns) {
            *value = match slot {
                Slot::Real(i) => self.real.values[i].value(),
                Slot::Integer(i) => self.integer.values[i].value(),
                Slot::Boolean(i) => self.boolean.values[i].value(),
            };
        }
    }
}
