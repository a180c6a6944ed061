//! The get and set tables of an instance, one pair per FMI type, built once from the
//! declarations. A getter table holds each value reference's getter (None where the variable is
//! of another type); a setter table holds, per state and value reference settable in it, the
//! setter and the closed interval its rule admits (`Check::real_interval` and its Integer and
//! Boolean twins, the very intervals `Check::judge` compares against). A call is then one lookup
//! and, for a set, two comparisons per value; a refusal is reported by the index of the value,
//! and the engine makes the message from the declaration (`Instance::refuse_set`, cold).

use model_description::{Description, Scalar, Var};

use crate::machine::Phase;

type Getter<M, T> = fn(&M) -> T;
type Setter<M, T> = fn(&mut M, T);

pub(crate) struct Getters<M, T>(Vec<Option<Getter<M, T>>>);

impl<M, T: Scalar> Getters<M, T> {
    fn of(description: &Description<M>) -> Self {
        let get = |var: &Var<M>| T::accessors(&var.access).map(|(get, _)| get);
        Getters(description.variables.iter().map(get).collect())
    }

    /// Reads every value, or stops at the first vr that is unknown or of another type and
    /// returns its index (`out` then holds the values before it).
    #[inline]
    pub(crate) fn read<C>(
        &self,
        model: &M,
        vrs: &[u32],
        out: &mut [C],
        convert: impl Fn(T) -> C,
    ) -> Result<(), usize> {
        for (i, (x, &vr)) in out.iter_mut().zip(vrs).enumerate() {
            match self.0.get(vr as usize) {
                Some(Some(get)) => *x = convert(get(model)),
                _ => return Err(i),
            }
        }
        Ok(())
    }
}

struct Entry<M, T> {
    set: Setter<M, T>,
    lo: T,
    hi: T,
}

/// One table per phase (`Phase::ALL[p]`), holding only the variables settable in it.
pub(crate) struct Setters<M, T>(Vec<Vec<Option<Entry<M, T>>>>);

impl<M, T: Scalar> Setters<M, T> {
    fn of(description: &Description<M>, settable: fn(&Var<M>, Phase) -> bool) -> Self {
        let entry = |var: &Var<M>, phase| {
            let (_, set) = T::accessors(&var.access)?;
            let (lo, hi) = T::interval(&var.check)?;
            settable(var, phase).then_some(Entry { set, lo, hi })
        };
        let table = |phase| {
            description
                .variables
                .iter()
                .map(|v| entry(v, phase))
                .collect()
        };
        Setters(Phase::ALL.into_iter().map(table).collect())
    }

    /// Writes every value, or writes none and returns the index of the first one refused (vr
    /// unknown, of another type or not settable in `phase`, or value outside the rule).
    #[inline]
    pub(crate) fn apply<C: Copy>(
        &self,
        phase: Phase,
        model: &mut M,
        vrs: &[u32],
        values: &[C],
        convert: impl Fn(C) -> T,
    ) -> Result<(), usize> {
        let table = &self.0[phase as usize];
        let admitted = |vr: u32, x: T| match table.get(vr as usize) {
            Some(Some(s)) if s.lo <= x && x <= s.hi => Some(s.set),
            _ => None,
        };
        if vrs.len() <= BATCH {
            // The usual call: the setters found while checking are kept, so that writing is one
            // indirect call per value.
            let mut setters: [Option<Setter<M, T>>; BATCH] = [None; BATCH];
            for (i, ((set, &vr), &x)) in setters.iter_mut().zip(vrs).zip(values).enumerate() {
                *set = admitted(vr, convert(x));
                if set.is_none() {
                    return Err(i);
                }
            }
            for (set, &x) in setters.iter().zip(values) {
                if let Some(set) = set {
                    set(model, convert(x));
                }
            }
            return Ok(());
        }
        if let Some(i) = vrs
            .iter()
            .zip(values)
            .position(|(&vr, &x)| admitted(vr, convert(x)).is_none())
        {
            return Err(i);
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            if let Some(set) = admitted(vr, convert(x)) {
                set(model, convert(x));
            }
        }
        Ok(())
    }
}

/// Calls of at most this many values keep their setters on the stack between check and write.
const BATCH: usize = 8;

/// The tables of the three types.
pub(crate) struct Tables<M> {
    reals: (Getters<M, f64>, Setters<M, f64>),
    integers: (Getters<M, i32>, Setters<M, i32>),
    booleans: (Getters<M, bool>, Setters<M, bool>),
}

impl<M> Tables<M> {
    /// `settable(var, phase)`: the state table of which variables fmi2Set* may change when.
    pub(crate) fn of(description: &Description<M>, settable: fn(&Var<M>, Phase) -> bool) -> Self {
        Tables {
            reals: (Getters::of(description), Setters::of(description, settable)),
            integers: (Getters::of(description), Setters::of(description, settable)),
            booleans: (Getters::of(description), Setters::of(description, settable)),
        }
    }
}

/// A model-side type with tables: picks its pair out of [`Tables`].
pub(crate) trait Tabled: Scalar {
    fn tables<M>(t: &Tables<M>) -> &(Getters<M, Self>, Setters<M, Self>);
}

impl Tabled for f64 {
    fn tables<M>(t: &Tables<M>) -> &(Getters<M, f64>, Setters<M, f64>) {
        &t.reals
    }
}

impl Tabled for i32 {
    fn tables<M>(t: &Tables<M>) -> &(Getters<M, i32>, Setters<M, i32>) {
        &t.integers
    }
}

impl Tabled for bool {
    fn tables<M>(t: &Tables<M>) -> &(Getters<M, bool>, Setters<M, bool>) {
        &t.booleans
    }
}
