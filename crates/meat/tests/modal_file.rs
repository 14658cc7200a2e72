//! The modal file (format version 2): a written file reads back and rewrites bit for bit; each kind of
//! damage (empty, bad magic, another version, truncated, too long, a flipped bit) and each kind of
//! nonsense a wrong writer could put behind a valid checksum gives its own error, never a panic.

use crate::common;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::OnceLock;

use meat::error::ModalFileError;
use meat::modal_file::{ModalData, HEADER_LEN, MAGIC, MAX_MODES, VERSION};
use meat::model::MeatModel;

fn data() -> &'static ModalData {
    static D: OnceLock<ModalData> = OnceLock::new();
    D.get_or_init(|| {
        let (red, ma, mb) = common::coarse_reduction();
        red.modal_data(&ma, &mb)
    })
}

fn bytes() -> &'static [u8] {
    static B: OnceLock<Vec<u8>> = OnceLock::new();
    B.get_or_init(|| data().to_bytes())
}

/// A file whose header (length, checksum) is right for `payload`, as a writer would frame it.
fn framed(payload: &[u8]) -> Vec<u8> {
    let mut out = MAGIC.to_vec();
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&crc32fast::hash(payload).to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

fn section(tag: &[u8; 4], body: &[u8]) -> Vec<u8> {
    [&tag[..], &(body.len() as u64).to_le_bytes(), body].concat()
}

/// The error of reading `bytes` (which must not read), its message checked to contain `says`.
fn refused(bytes: &[u8], says: &str) -> ModalFileError {
    let e = ModalData::from_bytes(bytes).expect_err("refused");
    assert!(e.to_string().contains(says), "{e:?}: `{e}` does not say `{says}`");
    e
}

#[test]
fn a_written_file_reads_back_and_rewrites_bit_identically() {
    let b = bytes();
    assert_eq!(&b[..8], MAGIC);
    assert_eq!(b[8..12], VERSION.to_le_bytes());
    assert_eq!(b[16..24], ((b.len() - HEADER_LEN) as u64).to_le_bytes());
    assert_eq!(b[12..16], crc32fast::hash(&b[HEADER_LEN..]).to_le_bytes());
    let read = ModalData::from_bytes(b).expect("reads");
    assert_eq!(&read, data());
    assert_eq!(read.to_bytes(), b, "rewritten bit for bit");

    let path = std::env::temp_dir().join(format!("meat-modal-file-{}.modes", std::process::id()));
    data().write(&path).expect("write");
    assert_eq!(std::fs::read(&path).expect("read back"), b);
    assert_eq!(MeatModel::load(&path).expect("load").n_links(), 130);
    let _ = std::fs::remove_file(&path);
    let missing = MeatModel::load(std::path::Path::new("/nonexistent/meat.modes")).err();
    assert!(matches!(missing, Some(ModalFileError::Io(_))), "{missing:?}");
}

#[test]
fn an_empty_file_or_another_magic_is_not_a_modal_file() {
    assert!(matches!(refused(&[], "empty"), ModalFileError::Empty));
    assert!(matches!(refused(b"NOTMEAT!xxxxxxxxxxxxxxxxxxxxxxxxxxxx", "MEATMODL"), ModalFileError::BadMagic));
    for at in 0..8 {
        let mut b = bytes().to_vec();
        b[at] ^= 0x20;
        assert!(matches!(refused(&b, "not a meat modal file"), ModalFileError::BadMagic), "byte {at}");
        assert!(matches!(refused(&b[..at + 1], "not a meat modal file"), ModalFileError::BadMagic), "byte {at}");
    }
}

#[test]
fn another_format_version_is_refused_saying_what_to_do() {
    // Version 1: the same body straight after the version, no checksum (what the old reducer wrote).
    let mut v1 = MAGIC.to_vec();
    v1.extend_from_slice(&1u32.to_le_bytes());
    v1.extend_from_slice(&bytes()[HEADER_LEN + 12..]);
    let e = refused(&v1, "format version 1, this reader reads version 2");
    assert!(matches!(e, ModalFileError::UnsupportedVersion { found: 1, supported: 2 }));
    assert!(e.to_string().contains("older reducer: write it again with this build's `reduce` binary"), "{e}");
    let mut v3 = bytes().to_vec();
    v3[8..12].copy_from_slice(&3u32.to_le_bytes());
    refused(&v3, "format version 3, this reader reads version 2 (written by a newer reducer");
    refused(&v3[..12], "format version 3");
}

#[test]
fn a_truncated_file_says_how_many_bytes_it_has_and_needs() {
    let b = bytes();
    for len in 8..HEADER_LEN {
        let e = refused(&b[..len], &format!("truncated inside its header: {len} bytes, the header alone is 24"));
        assert!(matches!(e, ModalFileError::TruncatedHeader { .. }), "{len}: {e:?}");
    }
    for len in 1..8 {
        // a prefix of the magic is a modal file cut short, not another kind of file
        assert!(matches!(refused(&b[..len], "truncated"), ModalFileError::TruncatedHeader { .. }), "{len}");
    }
    let full = b.len();
    for len in [HEADER_LEN, HEADER_LEN + 1, HEADER_LEN + 12, 1000, full / 2, full - 8, full - 1] {
        let e = refused(&b[..len], &format!("truncated: {len} bytes, its header declares {full}"));
        assert!(matches!(e, ModalFileError::Truncated { .. }), "{len}: {e:?}");
    }
    let longer = [b, &[0]].concat();
    let e = refused(&longer, &format!("too long: {} bytes, its header declares {full}", full + 1));
    assert!(matches!(e, ModalFileError::TooLong { .. }));
}

#[test]
fn a_flipped_bit_anywhere_after_the_version_is_caught() {
    let b = bytes();
    let stored = u32::from_le_bytes([b[12], b[13], b[14], b[15]]);
    // every 61st byte of the payload (its first and last included), each bit position in turn
    let offsets = (HEADER_LEN..b.len()).step_by(61).chain([b.len() - 1]);
    for (k, at) in offsets.enumerate() {
        let mut flipped = b.to_vec();
        flipped[at] ^= 1 << (k % 8);
        let e = refused(&flipped, "corrupt (checksum 0x");
        assert!(
            matches!(e, ModalFileError::ChecksumMismatch { found, expected } if expected == stored && found != stored),
            "byte {at}: {e:?}"
        );
        assert!(e.to_string().ends_with(&format!("expected {stored:#010x})")), "{e}");
    }
    for bit in 0..32 {
        let mut flipped = b.to_vec();
        flipped[12 + bit / 8] ^= 1 << (bit % 8);
        assert!(matches!(refused(&flipped, "checksum"), ModalFileError::ChecksumMismatch { .. }), "crc bit {bit}");
    }
    for bit in 0..64 {
        let mut flipped = b.to_vec();
        flipped[16 + bit / 8] ^= 1 << (bit % 8);
        let e = ModalData::from_bytes(&flipped).err();
        assert!(
            matches!(e, Some(ModalFileError::Truncated { .. } | ModalFileError::TooLong { .. })),
            "length bit {bit}: {e:?}"
        );
    }
}

#[test]
fn sections_are_framed_so_that_later_writers_can_add_one() {
    let modes = &bytes()[HEADER_LEN..];
    let with_more = framed(&[modes, &section(b"NOTE", b"[meat]\nE = 2e5\n")].concat());
    assert_eq!(&ModalData::from_bytes(&with_more).expect("an unknown section is skipped"), data());
    refused(&framed(&[modes, modes].concat()), "two MODE sections");
    refused(&framed(&section(b"NOTE", b"x")), "no MODE section");
    let n = modes.len() - 12;
    refused(&framed(&modes[..modes.len() - 1]), &format!("section MODE: {n} bytes, the payload has {} left", n - 1));
    refused(&framed(&[modes, b"DE"].concat()), "a section tag runs past the end of the payload");
    let (body, points) = (&modes[12..], data().table_normal.len());
    refused(
        &framed(&section(b"MODE", &body[..body.len() - 4])),
        &format!(
            "table normal forces: {points} elements of 8 bytes, the MODE section has {} bytes left",
            8 * points - 4
        ),
    );
    refused(&framed(&section(b"MODE", &[body, &[0]].concat())), "1 bytes after the MODE section's data");
}

/// Data a wrong writer could produce, each behind a valid checksum, and what the reader says.
fn nonsense() -> Vec<(ModalData, String)> {
    let d = data();
    let na = d.a.node_ids.len() as u32;
    let nb = d.b.node_ids.len() as u32;
    let with = |f: &dyn Fn(&mut ModalData)| {
        let mut m = d.clone();
        f(&mut m);
        m
    };
    vec![
        (with(&|m| m.links[7].a[0].0 = na), format!("link 8's end on A refers to kept node {na}, the muscle has {na}")),
        (with(&|m| m.grasp_nodes[2] = nb + 5), format!("the grasp patch refers to kept node {}", nb + 5)),
        (with(&|m| m.table_nodes[0] = u32::MAX), format!("a table friction point refers to kept node {}", u32::MAX)),
        (with(&|m| m.b.quads[3][1] = nb), format!("a surface quad of muscle B refers to kept node {nb}")),
        (with(&|m| m.b.shapes[11] = f64::NAN), "muscle B's mode shapes[11] = NaN (must be finite)".into()),
        (with(&|m| m.a.positions[2][1] = f64::INFINITY), "muscle A's node positions[7] = inf".into()),
        (with(&|m| m.a.mass = -1.0), "muscle A's mass = -1 (must be finite and > 0)".into()),
        (with(&|m| m.b.modal_mass[4] = 0.0), "muscle B's modal masses[4] = 0".into()),
        (with(&|m| m.a.omega[0] = f64::NAN), "muscle A's frequencies[0] = NaN".into()),
        (with(&|m| m.links[0].b[0].1 = f64::NAN), "link 1's weights".into()),
        (with(&|m| m.table_normal[1] = f64::NAN), "table normal forces[1] = NaN".into()),
        (with(&|m| m.params.friction_velocity = 0.0), "parameter friction velocity = 0".into()),
        (
            with(&|m| {
                m.grasp_weights.pop();
            }),
            "grasp or table arrays differ".into(),
        ),
        (with(&|m| m.b.zeta.push(0.1)), "muscle B's per-mode arrays differ in length".into()),
        (with(&|m| m.a.shapes.push(0.0)), "muscle A's node arrays inconsistent".into()),
        (
            with(&|m| {
                let n = MAX_MODES + 1;
                m.a = meat::modal_file::MuscleData {
                    omega: vec![1.0; n],
                    kind: vec![meat::reduction::ModeKind::Elastic; n],
                    modal_mass: vec![1.0; n],
                    zeta: vec![0.1; n],
                    node_ids: vec![0],
                    positions: vec![[0.0; 3]],
                    shapes: vec![0.0; 3 * n],
                    quads: vec![],
                    ..m.a.clone()
                }
            }),
            format!("muscle A: {} modes (at most {MAX_MODES})", MAX_MODES + 1),
        ),
    ]
}

#[test]
fn nonsense_behind_a_valid_checksum_is_refused_naming_the_field() {
    for (m, says) in nonsense() {
        refused(&m.to_bytes(), &says);
    }
    let mut bad_kind = bytes().to_vec();
    // A's mode kinds follow its mass and frequencies in the MODE section
    let at = HEADER_LEN + 12 + (8 + 9 * 8) + 8 + (8 + 8 * data().a.omega.len()) + 8;
    assert_eq!(bad_kind[at], data().a.kind[0].code());
    bad_kind[at] = 7;
    refused(&framed(&bad_kind[HEADER_LEN..]), "muscle A's mode kind: 7");
}

/// A wrong writer's random damage behind a valid checksum: a flipped bit at offsets all over the
/// MODE section either reads to data the meat model builds from, or is refused; nothing panics.
#[test]
fn flipped_bits_behind_a_valid_checksum_never_panic() {
    let payload = &bytes()[HEADER_LEN..];
    let (mut read, mut refused) = (0, 0);
    for (k, at) in (12..payload.len()).step_by(37).enumerate() {
        let mut p = payload.to_vec();
        p[at] ^= 1 << (k % 8);
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            ModalData::from_bytes(&framed(&p)).map(|d| MeatModel::new(d).map(|_| ()))
        }));
        match outcome {
            Ok(Ok(_)) => read += 1,
            Ok(Err(_)) => refused += 1,
            Err(_) => panic!("a flipped bit at payload byte {at} panicked"),
        }
    }
    assert!(read > 0 && refused > 0, "{read} read, {refused} refused");
}
