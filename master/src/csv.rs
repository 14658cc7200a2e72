//! `results.csv`: one row per recorded communication point, `time` and the recorded variables. Streaming:
//! rows are collected up to [`WRITE_BYTES`] and written, and flushed every `flush_every` rows and whenever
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

/// The longest text [`number_text`] gives (`-2.2250738585072014e-308`), and so the most [`put_short`] copies.
const SHORT: usize = 24;

/// Rows are collected up to this many bytes before they are written to the file (few, large writes).
const WRITE_BYTES: usize = 1 << 16;

/// Copies `text` (at most [`SHORT`] bytes) to the start of `dst` with two fixed-size copies that overlap,
/// not a call of memcpy: a row has hundreds of values of 1 to 24 bytes, and a libc call per value cost as
/// much as a third of zmij's formatting.
#[inline(always)]
fn put_short(dst: &mut [u8; SHORT], text: &[u8]) {
    let n = text.len();
    if n >= 16 {
        dst[..16].copy_from_slice(&text[..16]);
        dst[n - 16..n].copy_from_slice(&text[n - 16..]);
    } else if n >= 8 {
        dst[..8].copy_from_slice(&text[..8]);
        dst[n - 8..n].copy_from_slice(&text[n - 8..]);
    } else if n >= 4 {
        dst[..4].copy_from_slice(&text[..4]);
        dst[n - 4..n].copy_from_slice(&text[n - 4..]);
    } else if n > 0 {
        dst[0] = text[0];
        dst[n / 2] = text[n / 2];
        dst[n - 1] = text[n - 1];
    }
}

/// Rows collected for the file: `buf[..used]`; the bytes after them are room into which a text is copied
/// with fixed-size stores ([`put_short`]).
struct Rows {
    buf: Vec<u8>,
    used: usize,
}

impl Rows {
    /// Appends a text of at most [`SHORT`] bytes, after a comma when `comma`. `buf` grows when the room
    /// after `used` is short: only while the row that first crosses [`WRITE_BYTES`] is written (it then
    /// keeps its size).
    #[inline(always)]
    fn put(&mut self, comma: bool, text: &[u8]) {
        let at = self.used;
        if self.buf.len() < at + 1 + SHORT {
            self.buf.resize(at + 1 + SHORT, 0);
        }
        let Some(w) = self.buf.get_mut(at..).and_then(|b| b.first_chunk_mut::<{ 1 + SHORT }>()) else { return };
        w[0] = b',';
        let c = usize::from(comma);
        if let Some(dst) = w.get_mut(c..).and_then(|d| d.first_chunk_mut()) {
            put_short(dst, text);
        }
        self.used = at + c + text.len();
    }

    /// Appends a comma and a text of any length.
    fn put_long(&mut self, text: &[u8]) {
        let (at, end) = (self.used, self.used + 1 + text.len());
        if self.buf.len() < end {
            self.buf.resize(end, 0);
        }
        if let Some(dst) = self.buf.get_mut(at..end) {
            dst[0] = b',';
            dst[1..].copy_from_slice(text);
        }
        self.used = end;
    }
}

/// The text of a column that is not a String (into `number` or `integer`), and its value for the
/// statistics (NaN: none, as for a slot the bus lacks).
#[inline(always)]
fn column_text<'a>(slot: Slot, bus: &Bus, number: &'a mut zmij::Buffer, integer: &'a mut [u8; 11]) -> (&'a [u8], f64) {
    match slot.kind {
        BaseType::Real => {
            let v = bus.real.get(slot.index).copied().unwrap_or(f64::NAN);
            (number_text(number, v).as_bytes(), v)
        }
        BaseType::Boolean => {
            let b = bus.boolean.get(slot.index).copied();
            (if b.unwrap_or_default() { b"1" } else { b"0" }, b.map_or(f64::NAN, |b| f64::from(u8::from(b))))
        }
        BaseType::Integer => {
            let x = bus.integer.get(slot.index).copied();
            let mut rest = &mut integer[..];
            let _ = write!(rest, "{}", x.unwrap_or_default());
            let n = 11 - rest.len();
            (integer.get(..n).unwrap_or_default(), x.map_or(f64::NAN, f64::from))
        }
        // written with `Rows::put_long` instead (a field of any length)
        BaseType::String => (b"", f64::NAN),
    }
}

/// The streaming CSV of a run, with per-column statistics.
pub struct CsvWriter {
    path: PathBuf,
    file: File,
    rows_out: Rows,
    columns: Vec<Slot>,
    flush_every: u64,
    unflushed: u64,
    pub rows: u64,
    /// (min, max) per numeric column.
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
        let rows_out = Rows { buf: vec![0; WRITE_BYTES + 1 + SHORT], used: 0 };
        Ok(CsvWriter { path: path.to_owned(), file, rows_out, columns, flush_every: flush_every.max(1), unflushed: 0, rows: 0, ranges })
    }

    /// Appends the row of time `t`.
    pub fn write_row(&mut self, t: f64, bus: &Bus) -> Result<()> {
        let CsvWriter { rows_out: out, columns, ranges, .. } = self;
        let (mut number, mut integer) = (zmij::Buffer::new(), [0u8; 11]);
        out.put(false, number_text(&mut number, t).as_bytes());
        for (&slot, range) in columns.iter().zip(ranges.iter_mut()) {
            let v = if slot.kind == BaseType::String {
                out.put_long(csv_field(bus.string.get(slot.index).map_or("", String::as_str)).as_bytes());
                f64::NAN
            } else {
                let (text, v) = column_text(slot, bus, &mut number, &mut integer);
                out.put(true, text);
                v
            };
            if v.is_finite() {
                range.0 = range.0.min(v);
                range.1 = range.1.max(v);
            }
        }
        out.put(false, b"\n");
        self.rows += 1;
        self.unflushed += 1;
        if self.unflushed >= self.flush_every {
            self.flush()?;
        } else if self.rows_out.used >= WRITE_BYTES {
            self.write_out()?;
        }
        Ok(())
    }

    /// Writes the collected rows to the file (on a failed write they are dropped, not written twice).
    fn write_out(&mut self) -> Result<()> {
        let used = std::mem::take(&mut self.rows_out.used);
        let rows = self.rows_out.buf.get(..used).unwrap_or_default();
        self.file.write_all(rows).map_err(|e| Error::io(&self.path, e))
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

    /// Every length of text from 0 to SHORT lands whole, and nothing after it is touched.
    #[test]
    fn short_copies_are_exact() {
        let source: Vec<u8> = (b'a'..).take(SHORT).collect();
        for n in 0..=SHORT {
            let mut dst = [b'#'; SHORT];
            put_short(&mut dst, &source[..n]);
            assert_eq!(&dst[..n], &source[..n]);
            assert!(dst[n..].iter().all(|&b| b == b'#'), "length {n}");
        }
    }

    /// The row the writer replaced wrote (a String per row, zmij's checked `format`, `Display` for Integers):
    /// what results.csv must stay, byte for byte.
    fn reference_row(t: f64, bus: &Bus, columns: &[Slot]) -> String {
        let mut row = zmij::Buffer::new().format(t).to_owned();
        for slot in columns {
            row.push(',');
            match slot.kind {
                BaseType::Real => row.push_str(zmij::Buffer::new().format(bus.real.get(slot.index).copied().unwrap_or(f64::NAN))),
                BaseType::Integer => row.push_str(&bus.integer.get(slot.index).copied().unwrap_or_default().to_string()),
                BaseType::Boolean => row.push(if bus.boolean.get(slot.index).copied().unwrap_or_default() { '1' } else { '0' }),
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
        let reals = [0.0, -0.0, 1.0, 0.1, -2.2250738585072014e-308, 5e-324, f64::MAX, -1.5e16, 1e-7, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.23676999999999998];
        let strings = ["", "plain", "a,b", "say \"hi\"", "two\nlines", "a long string that does not fit one window of twenty-four bytes"];
        let kinds = [BaseType::Real, BaseType::Real, BaseType::Boolean, BaseType::Integer, BaseType::String, BaseType::Real];
        let mut columns: Vec<Slot> = (0..61).map(|i| Slot { kind: kinds[i % kinds.len()], index: i / kinds.len() }).collect();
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
                    real: (0..30).map(|_| (rand(), rand())).map(|(a, b)| if a % 3 == 0 { f64::from_bits(b) } else { reals[b as usize % reals.len()] }).collect(),
                    integer: (0..11).map(|_| [0, -1, 42, i32::MIN, i32::MAX, rand() as i32][rand() as usize % 6]).collect(),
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
