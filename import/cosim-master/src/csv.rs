//! The result file: a header `time,Instance.var,...`, then one line per row (lines end with LF).
//!
//! Header fields are quoted as RFC 4180 says: a name containing `,`, `"`, CR or LF is written
//! between `"`, each `"` doubled; any other name as is. A leading `=`, `+`, `-` or `@` is left
//! as is too (no `'` prefix): the names are the FMUs' own, scripts look columns up by them, and
//! every header field starts with the instance name, an FMU's modelIdentifier. Data cells are
//! numbers (negative ones start with `-`), never quoted.

use std::io::Write;

use crate::sim::RowSink;
use crate::variables::{real_text, write_real, write_value, Value, MAX_REAL_TEXT};

/// Writes rows into `out` (give it a buffered writer): each line is built in a reused buffer
/// with [`write_value`], so a row allocates nothing.
pub struct CsvSink<W: Write> {
    out: W,
    line: Vec<u8>,
    texts: RealTexts,
}

/// The text of recently written Reals, by bit pattern. A row repeats many values: an input
/// column holds the source's output of this row or the previous one, and unused inputs and
/// references stay constant. A hit copies the text instead of formatting it again; the same
/// bits always give the same text, so the file is exactly what [`write_real`] writes.
struct RealTexts {
    slots: Vec<(u64, u8, [u8; MAX_REAL_TEXT])>,
}

impl RealTexts {
    const BITS: u32 = 9;

    fn new() -> Self {
        // len 0 marks an empty slot (no Real has an empty text).
        RealTexts {
            slots: vec![(0, 0, [0; MAX_REAL_TEXT]); 1 << Self::BITS],
        }
    }

    #[inline(always)]
    fn write(&mut self, out: &mut Vec<u8>, x: f64) {
        let bits = x.to_bits();
        let slot = &mut self.slots
            [(bits.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> (64 - Self::BITS)) as usize];
        if slot.1 != 0 && slot.0 == bits {
            // The whole fixed-size array, then the cut: an inlined copy, no memcpy call.
            let end = out.len() + slot.1 as usize;
            out.extend_from_slice(&slot.2);
            out.truncate(end);
        } else {
            Self::format_into(slot, out, x);
        }
    }

    /// A miss: format `x` into `slot`, then append it to `out`.
    #[inline(never)]
    fn format_into(slot: &mut (u64, u8, [u8; MAX_REAL_TEXT]), out: &mut Vec<u8>, x: f64) {
        let mut buffer = zmij::Buffer::new();
        let text = real_text(&mut buffer, x).as_bytes();
        slot.0 = x.to_bits();
        slot.1 = text.len() as u8;
        slot.2[..text.len()].copy_from_slice(text);
        let end = out.len() + text.len();
        out.extend_from_slice(&slot.2);
        out.truncate(end);
    }
}

impl<W: Write> CsvSink<W> {
    pub fn new(mut out: W, columns: &[String]) -> std::io::Result<Self> {
        let mut header = b"time".to_vec();
        for name in columns {
            header.push(b',');
            write_text(&mut header, name);
        }
        header.push(b'\n');
        out.write_all(&header)?;
        let line = Vec::with_capacity((MAX_REAL_TEXT + 1) * (columns.len() + 1));
        let texts = RealTexts::new();
        Ok(Self { out, line, texts })
    }

    pub fn finish(mut self) -> std::io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}

impl<W: Write> RowSink for CsvSink<W> {
    fn row(&mut self, time: f64, values: &[Value]) -> std::io::Result<()> {
        self.line.clear();
        write_real(&mut self.line, time);
        for &v in values {
            self.line.push(b',');
            match v {
                Value::Real(x) => self.texts.write(&mut self.line, x),
                other => write_value(&mut self.line, other),
            }
        }
        self.line.push(b'\n');
        self.out.write_all(&self.line)
    }
}

/// Append `text` as one CSV field: between `"` (each `"` doubled) if it contains `,`, `"`, CR or
/// LF, else as is.
pub fn write_text(out: &mut Vec<u8>, text: &str) {
    if !text.contains([',', '"', '\r', '\n']) {
        out.extend_from_slice(text.as_bytes());
        return;
    }
    out.push(b'"');
    for part in text.split_inclusive('"') {
        out.extend_from_slice(part.as_bytes());
        if part.ends_with('"') {
            out.push(b'"');
        }
    }
    out.push(b'"');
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

    #[test]
    fn header_fields_are_quoted_as_rfc_4180_says_numbers_never() {
        let names = [
            "P.A[1,2]",
            "P.say \"hi\"",
            "P.two\nlines",
            "P.cr\r",
            "\"",
            "=1+1",
            "+x",
            "-x",
            "@x",
            "P.plain_x",
        ];
        let names: Vec<String> = names.iter().map(|&n| n.to_owned()).collect();
        let mut csv = CsvSink::new(Vec::new(), &names).unwrap();
        let row = [-1.5, -0.0, 2.0, -1e-300, 0.0, -3.0, 1.0, 4.0, 5.0, -7.25];
        let values: Vec<Value> = row.iter().map(|&x| Value::Real(x)).collect();
        csv.row(-2.0, &values).unwrap();
        let text = String::from_utf8(csv.finish().unwrap()).unwrap();
        assert_eq!(
            text,
            "time,\"P.A[1,2]\",\"P.say \"\"hi\"\"\",\"P.two\nlines\",\"P.cr\r\",\"\"\"\",\
             =1+1,+x,-x,@x,P.plain_x\n\
             -2.0,-1.5,-0.0,2.0,-1e-300,0.0,-3.0,1.0,4.0,5.0,-7.25\n"
        );
    }

    #[test]
    fn remembered_texts_are_the_texts_of_the_same_bits() {
        // Many values competing for few slots, each written several times, some colliding:
        // every line must be exactly what formatting each value afresh gives.
        let names: Vec<String> = (0..40).map(|i| format!("c{i}")).collect();
        let mut csv = CsvSink::new(Vec::new(), &names).unwrap();
        let mut expected = String::from("time,") + &names.join(",") + "\n";
        let mut rows = Vec::new();
        for r in 0..300u32 {
            let row: Vec<f64> = (0..40u32)
                .map(|c| match c % 4 {
                    0 => 0.0,
                    1 => (r / 3 + c) as f64 * 0.1,
                    2 => f64::from_bits(0x3ff0_0000_0000_0000 ^ ((r * 7919 + c) as u64) << 20),
                    _ => -1.0 / (1.0 + ((r + c) % 17) as f64),
                })
                .collect();
            rows.push(row);
        }
        for (r, row) in rows.iter().enumerate() {
            let values: Vec<Value> = row.iter().map(|&x| Value::Real(x)).collect();
            csv.row(r as f64, &values).unwrap();
            let texts: Vec<String> = row.iter().map(|&x| Value::Real(x).to_string()).collect();
            expected += &format!("{}.0,{}\n", r, texts.join(","));
        }
        assert_eq!(String::from_utf8(csv.finish().unwrap()).unwrap(), expected);
    }
}
