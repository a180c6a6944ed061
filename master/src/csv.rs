//! The result file: a header `time,Instance.var,...`, then one line per row.

use std::io::Write;

use crate::sim::RowSink;
use crate::variables::{write_value, Value};

/// Writes rows into `out` (give it a buffered writer): each line is built in a reused buffer
/// with [`write_value`], so a row allocates nothing.
pub struct CsvSink<W: Write> {
    out: W,
    line: Vec<u8>,
}

impl<W: Write> CsvSink<W> {
    pub fn new(mut out: W, columns: &[String]) -> std::io::Result<Self> {
        writeln!(out, "time,{}", columns.join(","))?;
        let line = Vec::with_capacity(32 * (columns.len() + 1));
        Ok(Self { out, line })
    }

    pub fn finish(mut self) -> std::io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}

impl<W: Write> RowSink for CsvSink<W> {
    fn row(&mut self, time: f64, values: &[Value]) -> std::io::Result<()> {
        self.line.clear();
        write_value(&mut self.line, Value::Real(time));
        for &v in values {
            self.line.push(b',');
            write_value(&mut self.line, v);
        }
        self.line.push(b'\n');
        self.out.write_all(&self.line)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_comma_separated_round_trips() {
        let mut csv =
            CsvSink::new(Vec::new(), &["A.x".into(), "A.n".into(), "A.b".into()]).unwrap();
        let x = 22.5f64.to_radians();
        csv.row(
            0.001,
            &[Value::Real(x), Value::Integer(3), Value::Boolean(true)],
        )
        .unwrap();
        csv.row(
            1e-7,
            &[Value::Real(-0.0), Value::Integer(-1), Value::Boolean(false)],
        )
        .unwrap();
        let text = String::from_utf8(csv.finish().unwrap()).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "time,A.x,A.n,A.b");
        assert_eq!(lines[1], format!("0.001,{x:?},3,1"));
        assert_eq!(lines[2], "1e-7,-0.0,-1,0");
        let back: f64 = lines[1].split(',').nth(1).unwrap().parse().unwrap();
        assert_eq!(back.to_bits(), x.to_bits());
    }
}
