//! `--initial-values CSV`: every parameter, calculated parameter and `--set` variable as the
//! FMUs report it after initialization, next to the value `--set` gave it. Scripts read the
//! FMUs' own values from here instead of re-deriving them from start values and rules. The
//! variable names are quoted as in the result's header ([`crate::csv::write_text`]).

use std::io::{self, Write};

use crate::sets::StartValue;
use crate::sim::Slave;
use crate::variables::{write_value, Causality, FmuInfo, Value, VarType};

/// The variables listed: (fmu, var) in FMU then modelDescription order.
fn listed(fmus: &[FmuInfo], starts: &[StartValue]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (f, info) in fmus.iter().enumerate() {
        for (v, var) in info.vars.iter().enumerate() {
            let set = starts.iter().any(|s| (s.fmu, s.var) == (f, v));
            let parameter = matches!(
                var.causality,
                Causality::Parameter | Causality::CalculatedParameter
            );
            if var.ty != VarType::Other && (set || parameter) {
                out.push((f, v));
            }
        }
    }
    out
}

fn read<S: Slave>(slave: &mut S, vr: u32, ty: VarType) -> Result<Value, &'static str> {
    let ok = |st: crate::sim::Status| st.is_success();
    match ty {
        VarType::Real => {
            let mut x = [0.0];
            ok(slave.get_real(&[vr], &mut x))
                .then_some(Value::Real(x[0]))
                .ok_or("fmi2GetReal")
        }
        VarType::Integer => {
            let mut x = [0];
            ok(slave.get_integer(&[vr], &mut x))
                .then_some(Value::Integer(x[0]))
                .ok_or("fmi2GetInteger")
        }
        _ => {
            let mut x = [false];
            ok(slave.get_boolean(&[vr], &mut x))
                .then_some(Value::Boolean(x[0]))
                .ok_or("fmi2GetBoolean")
        }
    }
}

/// Write `variable,causality,set,value` rows (set is empty where `--set` did not name it).
pub fn write<S: Slave, W: Write>(
    out: &mut W,
    fmus: &[FmuInfo],
    starts: &[StartValue],
    slaves: &mut [S],
) -> io::Result<()> {
    writeln!(out, "variable,causality,set,value")?;
    let mut line = Vec::new();
    for (f, v) in listed(fmus, starts) {
        let var = &fmus[f].vars[v];
        let value = read(&mut slaves[f], var.vr, var.ty).map_err(|call| {
            io::Error::other(format!(
                "{}: {}({}) failed after initialization",
                fmus[f].instance,
                crate::status::call_name(slaves[f].fmi_version(), call),
                var.name
            ))
        })?;
        line.clear();
        crate::csv::write_text(&mut line, &format!("{}.{}", fmus[f].instance, var.name));
        write!(line, ",{},", var.causality)?;
        // The last --set of a variable is the one applied.
        if let Some(s) = starts.iter().rev().find(|s| (s.fmu, s.var) == (f, v)) {
            write_value(&mut line, s.value);
        }
        line.push(b',');
        write_value(&mut line, value);
        line.push(b'\n');
        out.write_all(&line)?;
    }
    out.flush()
}
