//! `results.csv`: one row per recorded communication point, `time` and the recorded variables. Streaming:
//! rows are collected and written in large pieces, and flushed every `flush_every` rows and whenever
//! the run ends (also by an error), so a crash keeps what was written.

use crate::bus::{Bus, Slot};
use crate::error::{Error, Result};
use fmi2::model_description::BaseType;
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The text of a number that reads back bit for bit: the shortest round-trip decimal (zmij, into `buffer`),
/// in exponent form when very small or large; `NaN`, `inf`, `-inf` as Rust writes them.
pub fn number_text(buffer: &mut zmij::Buffer, v: f64) -> &str {
    if v.is_finite() {
        // the shortest decimal that reads back to the same f64 (e.g. 0.1, 1.0, 1e-7, 1.5e16)
        buffer.format_finite(v)
    } else if v.is_nan() {
        "NaN"
    } else if v > 0.0 {
        "inf"
    } else {
        "-inf"
    }
}

/// A CSV field, quoted when it needs to be (RFC 4180).
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// Rows are collected up to this many bytes before they are written to the file (few, large writes).
const WRITE_BYTES: usize = 1 << 16;

/// Appends the text of column `slot` to `row`; returns its value as a number for the statistics (NaN: none,
/// as for a String or a slot the bus lacks).
fn push_column(row: &mut Vec<u8>, slot: Slot, bus: &Bus, number: &mut zmij::Buffer) -> f64 {
    match slot.kind {
        BaseType::Real => {
            let v = bus.real.get(slot.index).copied().unwrap_or(f64::NAN);
            row.extend_from_slice(number_text(number, v).as_bytes());
            v
        }
        BaseType::Integer => {
            let x = bus.integer.get(slot.index).copied();
            let _ = write!(row, "{}", x.unwrap_or_default());
            x.map_or(f64::NAN, f64::from)
        }
        BaseType::Boolean => {
            let b = bus.boolean.get(slot.index).copied();
            row.push(if b.unwrap_or_default() { b'1' } else { b'0' });
            b.map_or(f64::NAN, |b| f64::from(u8::from(b)))
        }
        BaseType::String => {
            row.extend_from_slice(csv_field(bus.string.get(slot.index).map_or("", String::as_str)).as_bytes());
            f64::NAN
        }
    }
}

/// The streaming CSV of a run, with per-column statistics.
pub struct CsvWriter {
    path: PathBuf,
    file: File,
    /// Rows not yet written to the file.
    pending: Vec<u8>,
    columns: Vec<Slot>,
    flush_every: u64,
    unflushed: u64,
    pub rows: u64,
    /// (min, max) of the finite values per column.
    pub ranges: Vec<(f64, f64)>,
}

impl CsvWriter {
    /// Creates `path` and writes the header `time,<names>`.
    pub fn create(path: &Path, names: &[String], columns: Vec<Slot>, flush_every: u64) -> Result<CsvWriter> {
        let mut file = File::create(path).map_err(|e| Error::io(path, e))?;
        let mut header = String::from("time");
        for n in names {
            header.push(',');
            header.push_str(&csv_field(n));
        }
        header.push('\n');
        file.write_all(header.as_bytes()).map_err(|e| Error::io(path, e))?;
        let ranges = vec![(f64::INFINITY, f64::NEG_INFINITY); columns.len()];
        let pending = Vec::with_capacity(2 * WRITE_BYTES);
        Ok(CsvWriter {
            path: path.to_owned(),
            file,
            pending,
            columns,
            flush_every: flush_every.max(1),
            unflushed: 0,
            rows: 0,
            ranges,
        })
    }

    /// Appends the row of time `t`.
    pub fn write_row(&mut self, t: f64, bus: &Bus) -> Result<()> {
        let mut number = zmij::Buffer::new();
        self.pending.extend_from_slice(number_text(&mut number, t).as_bytes());
        for (&slot, range) in self.columns.iter().zip(&mut self.ranges) {
            self.pending.push(b',');
            let v = push_column(&mut self.pending, slot, bus, &mut number);
            if v.is_finite() {
                range.0 = range.0.min(v);
                range.1 = range.1.max(v);
            }
        }
        self.pending.push(b'\n');
        self.rows += 1;
        self.unflushed += 1;
        if self.unflushed >= self.flush_every {
            self.flush()?;
        } else if self.pending.len() >= WRITE_BYTES {
            self.write_out()?;
        }
        Ok(())
    }

    /// Writes the collected rows to the file (on a failed write they are dropped, not written twice).
    fn write_out(&mut self) -> Result<()> {
        let written = self.file.write_all(&self.pending).map_err(|e| Error::io(&self.path, e));
        self.pending.clear();
        written
    }

    pub fn flush(&mut self) -> Result<()> {
        self.unflushed = 0;
        self.write_out()
    }
}

impl Drop for CsvWriter {
    fn drop(&mut self) {
        let _ = self.write_out();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_bit_for_bit() {
        let values = [
            0.0,
            -0.0,
            1.0,
            0.1,
            -2.5e-7,
            1e15,
            1.0e300,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            0.1 + 0.2,
            std::f64::consts::PI,
            -123456.789,
        ];
        for v in values {
            let s = number_text(&mut zmij::Buffer::new(), v).to_owned();
            let back: f64 = s.parse().expect("parses");
            assert_eq!(back.to_bits(), v.to_bits(), "{v} written as {s}");
        }
        for (v, text) in [(f64::NAN, "NaN"), (-f64::NAN, "NaN"), (f64::INFINITY, "inf"), (f64::NEG_INFINITY, "-inf")] {
            assert_eq!(number_text(&mut zmij::Buffer::new(), v), text);
        }
    }

    /// A row built another way (a String per row, zmij's checked `format`, `Display` for Integers): what
    /// results.csv must be, byte for byte.
    fn reference_row(t: f64, bus: &Bus, columns: &[Slot]) -> String {
        let mut row = zmij::Buffer::new().format(t).to_owned();
        for slot in columns {
            row.push(',');
            match slot.kind {
                BaseType::Real => {
                    row.push_str(zmij::Buffer::new().format(bus.real.get(slot.index).copied().unwrap_or(f64::NAN)))
                }
                BaseType::Integer => {
                    row.push_str(&bus.integer.get(slot.index).copied().unwrap_or_default().to_string())
                }
                BaseType::Boolean => {
                    row.push(if bus.boolean.get(slot.index).copied().unwrap_or_default() { '1' } else { '0' })
                }
                BaseType::String => row.push_str(&csv_field(bus.string.get(slot.index).map_or("", String::as_str))),
            }
        }
        row.push('\n');
        row
    }

    /// Rows of every kind of column and value (NaN, infinities, -0.0, subnormals, the longest texts, i32
    /// extremes, Strings to be quoted and longer than a copy window, slots the bus lacks), enough of them to
    /// cross the write size several times, flushed every few rows or never: the file is the reference
    /// rows, byte for byte, and the ranges are the finite values' min and max.
    #[test]
    fn rows_are_those_of_the_reference_formatter() {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut rand = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let reals = [
            0.0,
            -0.0,
            1.0,
            0.1,
            -2.2250738585072014e-308,
            5e-324,
            f64::MAX,
            -1.5e16,
            1e-7,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.23676999999999998,
        ];
        let strings = [
            "",
            "plain",
            "a,b",
            "say \"hi\"",
            "two\nlines",
            "a long string of more than twenty-four bytes, the longest number",
        ];
        let kinds =
            [BaseType::Real, BaseType::Real, BaseType::Boolean, BaseType::Integer, BaseType::String, BaseType::Real];
        let mut columns: Vec<Slot> =
            (0..61).map(|i| Slot { kind: kinds[i % kinds.len()], index: i / kinds.len() }).collect();
        columns.push(Slot { kind: BaseType::Real, index: 999 });
        columns.push(Slot { kind: BaseType::Integer, index: 999 });
        columns.push(Slot { kind: BaseType::Boolean, index: 999 });
        let names: Vec<String> = (0..columns.len()).map(|i| format!("c{i}")).collect();
        let dir = tempfile::tempdir().expect("temporary directory");
        for flush_every in [1, 7, 1_000_000] {
            let path = dir.path().join(format!("rows{flush_every}.csv"));
            let mut csv = CsvWriter::create(&path, &names, columns.clone(), flush_every).expect("creates");
            let mut expected = String::from("time");
            for n in &names {
                expected.push(',');
                expected.push_str(n);
            }
            expected.push('\n');
            let mut ranges = vec![(f64::INFINITY, f64::NEG_INFINITY); columns.len()];
            for r in 0..2000 {
                // a random bit pattern for a third of the Reals and the last Integer choice
                let bus = Bus {
                    real: (0..30)
                        .map(|_| (rand(), rand()))
                        .map(|(a, b)| if a % 3 == 0 { f64::from_bits(b) } else { reals[b as usize % reals.len()] })
                        .collect(),
                    integer: (0..11)
                        .map(|_| [0, -1, 42, i32::MIN, i32::MAX, rand() as i32][rand() as usize % 6])
                        .collect(),
                    boolean: (0..11).map(|_| rand() % 2 == 0).collect(),
                    string: (0..11).map(|_| strings[rand() as usize % strings.len()].to_owned()).collect(),
                };
                let t = r as f64 * 1e-3;
                csv.write_row(t, &bus).expect("writes");
                expected.push_str(&reference_row(t, &bus, &columns));
                for (slot, range) in columns.iter().zip(&mut ranges) {
                    let v = bus.number(*slot);
                    if v.is_finite() {
                        *range = (range.0.min(v), range.1.max(v));
                    }
                }
            }
            csv.flush().expect("flushes");
            let written = std::fs::read_to_string(&path).expect("reads back");
            assert!(written == expected, "flush every {flush_every}: the rows differ from the reference");
            let bits = |r: &[(f64, f64)]| r.iter().map(|(a, b)| (a.to_bits(), b.to_bits())).collect::<Vec<_>>();
            assert_eq!(bits(&csv.ranges), bits(&ranges));
        }
    }
}
