//! FMU state snapshots (`fmi2GetFMUstate` …) and their serialized form.
//!
//! A snapshot holds the model's [`FmuModel::State`](super::FmuModel::State) and the instance's own state
//! (machine state, time, experiment bounds). Serialized layout, little-endian:
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `FMI2RSst` |
//! | 4 | format version ([`FORMAT_VERSION`]) |
//! | 4 + n | GUID of the model description, length-prefixed UTF-8 |
//! | 8 | payload length |
//! | 4 | CRC-32 of the payload |
//! | payload | postcard encoding of [`Snapshot`] |
//!
//! Deserialization refuses other magic, versions, GUIDs (a state of another model or of another variable
//! table), truncated or trailing bytes, and a payload whose checksum differs: postcard reads most corrupted
//! payloads as some other snapshot (a flipped bit of a float is another float), which would be restored as
//! garbage dynamics.

use super::instance::Phase;
use serde::{Deserialize, Serialize};

pub const MAGIC: [u8; 8] = *b"FMI2RSst";
pub const FORMAT_VERSION: u32 = 2;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Snapshot<S> {
    /// The machine state it was taken in (any but Error and Fatal).
    pub phase: Phase,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_successful_time: f64,
    pub model: S,
}

impl<S: Serialize> Snapshot<S> {
    pub fn to_bytes(&self, guid: &str) -> Result<Vec<u8>, String> {
        let payload = postcard::to_stdvec(self).map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
        let mut out = Vec::with_capacity(28 + guid.len() + payload.len());
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
        out.extend_from_slice(guid.as_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
        out.extend_from_slice(&payload);
        Ok(out)
    }
}

/// Splits `n` bytes off the front of `bytes`, or says what was being read when they ran out.
fn take<'a>(bytes: &mut &'a [u8], n: usize, what: &str) -> Result<&'a [u8], String> {
    if bytes.len() < n {
        return Err(format!("serialized FMU state is truncated (in its {what})"));
    }
    let (head, tail) = bytes.split_at(n);
    *bytes = tail;
    Ok(head)
}

fn le_u32(b: &[u8]) -> u32 {
    let mut a = [0u8; 4];
    a.copy_from_slice(b);
    u32::from_le_bytes(a)
}

impl<S: for<'de> Deserialize<'de>> Snapshot<S> {
    pub fn from_bytes(mut bytes: &[u8], guid: &str) -> Result<Self, String> {
        let b = &mut bytes;
        if take(b, 8, "magic")? != MAGIC {
            return Err("these bytes are not a serialized FMU state of this exporter (bad magic)".to_owned());
        }
        let version = le_u32(take(b, 4, "version")?);
        if version != FORMAT_VERSION {
            return Err(format!("serialized FMU state has format version {version}, this FMU reads {FORMAT_VERSION}"));
        }
        let n = le_u32(take(b, 4, "GUID length")?) as usize;
        let theirs = take(b, n, "GUID")?;
        if theirs != guid.as_bytes() {
            return Err(format!(
                "serialized FMU state belongs to another model (GUID {}, this FMU is {guid})",
                String::from_utf8_lossy(theirs)
            ));
        }
        let mut len = [0u8; 8];
        len.copy_from_slice(take(b, 8, "payload length")?);
        let len = usize::try_from(u64::from_le_bytes(len)).map_err(|_| "payload length overflows".to_owned())?;
        let crc = le_u32(take(b, 4, "checksum")?);
        let payload = take(b, len, "payload")?;
        if !b.is_empty() {
            return Err(format!("serialized FMU state has {} trailing bytes", b.len()));
        }
        if crc32fast::hash(payload) != crc {
            return Err("serialized FMU state is corrupt (its checksum does not match)".to_owned());
        }
        let (snap, rest) =
            postcard::take_from_bytes(payload).map_err(|e| format!("serialized FMU state is corrupt: {e}"))?;
        if !rest.is_empty() {
            return Err("serialized FMU state payload has trailing bytes".to_owned());
        }
        Ok(snap)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn snap() -> Snapshot<Vec<f64>> {
        Snapshot {
            phase: Phase::StepComplete,
            time: 0.1 + 0.2,
            start_time: 0.0,
            stop_time: Some(10.0),
            last_successful_time: 0.3,
            model: vec![1.0 / 3.0, -0.0, f64::MIN_POSITIVE],
        }
    }

    #[test]
    fn round_trip_is_bit_identical() {
        let bytes = snap().to_bytes("{g}").unwrap();
        let back: Snapshot<Vec<f64>> = Snapshot::from_bytes(&bytes, "{g}").unwrap();
        assert_eq!(back.time.to_bits(), snap().time.to_bits());
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&back.model), bits(&snap().model));
    }

    /// The phase is serialized as the index of its variant: the savable states keep the encoding of format
    /// version 1 (Instantiated 0 … Terminated 4).
    #[test]
    fn the_phase_encoding_is_that_of_format_version_1() {
        use Phase::*;
        for (i, p) in [Instantiated, InitializationMode, StepComplete, StepFailed, Terminated].into_iter().enumerate() {
            assert_eq!(postcard::to_stdvec(&p).unwrap(), [i as u8]);
        }
    }

    #[test]
    fn every_truncation_is_refused() {
        let bytes = snap().to_bytes("{g}").unwrap();
        for n in 0..bytes.len() {
            let r: Result<Snapshot<Vec<f64>>, _> = Snapshot::from_bytes(&bytes[..n], "{g}");
            assert!(r.is_err(), "truncated to {n} bytes was accepted");
        }
    }

    /// A flipped bit anywhere in the payload is refused, though postcard would read most such payloads.
    #[test]
    fn every_bit_flip_in_the_payload_is_refused() {
        let bytes = snap().to_bytes("{g}").unwrap();
        let payload = bytes.len() - postcard::to_stdvec(&snap()).unwrap().len();
        for at in payload..bytes.len() {
            for bit in 0..8 {
                let mut bad = bytes.clone();
                bad[at] ^= 1 << bit;
                let e = Snapshot::<Vec<f64>>::from_bytes(&bad, "{g}").unwrap_err();
                assert!(e.contains("checksum"), "byte {at} bit {bit}: {e}");
            }
        }
    }

    #[test]
    fn foreign_bytes_are_refused() {
        let bytes = snap().to_bytes("{g}").unwrap();
        let other: Result<Snapshot<Vec<f64>>, _> = Snapshot::from_bytes(&bytes, "{other}");
        assert!(other.unwrap_err().contains("another model"));
        let mut bad = bytes.clone();
        bad[0] ^= 1;
        assert!(Snapshot::<Vec<f64>>::from_bytes(&bad, "{g}").unwrap_err().contains("magic"));
        let mut newer = bytes.clone();
        newer[8] = 3;
        assert!(Snapshot::<Vec<f64>>::from_bytes(&newer, "{g}").unwrap_err().contains("version"));
        let mut longer = bytes;
        longer.push(0);
        assert!(Snapshot::<Vec<f64>>::from_bytes(&longer, "{g}").unwrap_err().contains("trailing"));
    }
}
