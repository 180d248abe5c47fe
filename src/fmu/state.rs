//! Serialized FMU state: a versioned, pointer-free byte format.
//!
//! Envelope (all integers little-endian):
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `FFSFMU2S` |
//! | 4 | format version ([`FORMAT_VERSION`]) |
//! | 38 | GUID of the model (ties the state to one modelDescription.xml) |
//! | 8 | payload length n |
//! | n | payload: layer part (FMI state, time, …) then the model's part |
//! | 8 | FNV-1a 64 checksum of everything before it |
//!
//! A truncated, extended or corrupted buffer, another model's or another version's state is
//! rejected with a message saying what was expected and what was found. The checksum guards
//! against accidents, not forgery: whatever the envelope holds is validated on restore as if
//! each value had been set through `fmi2Set*`.
//!
//! The primitives are those of [`crate::codec`], which the models also use for their own parts:
//! there is one state format.

use super::variables::{Value, VarType};
pub use crate::codec::{checksum, StateReader, StateWriter};

/// First bytes of every serialized state.
pub const MAGIC: &[u8; 8] = b"FFSFMU2S";
/// Bumped whenever the layout of the envelope or of the layer's part changes.
pub const FORMAT_VERSION: u32 = 2;
const GUID_LEN: usize = 38;
const HEADER: usize = 8 + 4 + GUID_LEN + 8;

/// Appends a value of a variable in the layout of its type (the type itself is not written: the
/// reader knows it from the variable table).
pub fn write_value(w: &mut StateWriter, v: &Value) {
    match v {
        Value::Real(x) => w.f64(*x),
        Value::Integer(i) => w.i32(*i),
        Value::Boolean(b) => w.bool(*b),
        Value::String(s) => w.str(s),
    }
}

/// Reads a value of type `ty` written by [`write_value`].
pub fn read_value(r: &mut StateReader<'_>, ty: VarType) -> Result<Value, String> {
    Ok(match ty {
        VarType::Real => Value::Real(r.f64()?),
        VarType::Integer => Value::Integer(r.i32()?),
        VarType::Boolean => Value::Boolean(r.bool()?),
        VarType::String => Value::String(r.string()?),
    })
}

/// Wrap `payload` in the envelope for the model with `guid`.
pub fn seal(guid: &str, payload: &[u8]) -> Vec<u8> {
    debug_assert_eq!(guid.len(), GUID_LEN);
    let mut out = Vec::with_capacity(HEADER + payload.len() + 8);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    let mut g = [b' '; GUID_LEN];
    let n = guid.len().min(GUID_LEN);
    g[..n].copy_from_slice(&guid.as_bytes()[..n]);
    out.extend_from_slice(&g);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    let sum = checksum(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// Check the envelope of `bytes` for the model with `guid` and return the payload.
pub fn open<'a>(guid: &str, bytes: &'a [u8]) -> Result<&'a [u8], String> {
    if bytes.len() < HEADER + 8 {
        return Err(format!(
            "serialized state too short: expected at least {} bytes, received {}",
            HEADER + 8,
            bytes.len()
        ));
    }
    if &bytes[..8] != MAGIC {
        return Err(format!(
            "not a serialized state of this FMU: expected magic {}, found bytes {:02x?}",
            String::from_utf8_lossy(MAGIC),
            &bytes[..8]
        ));
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != FORMAT_VERSION {
        return Err(format!("serialized state format version {version}, expected {FORMAT_VERSION}"));
    }
    let g = &bytes[12..12 + GUID_LEN];
    if g != guid.as_bytes() {
        return Err(format!("serialized state of model {}, expected model {guid}", String::from_utf8_lossy(g)));
    }
    let n = u64::from_le_bytes(bytes[HEADER - 8..HEADER].try_into().expect("8 bytes"));
    let expected = (HEADER as u64).saturating_add(n).saturating_add(8);
    if bytes.len() as u64 != expected {
        return Err(format!(
            "serialized state length: the header announces {expected} bytes, received {}",
            bytes.len()
        ));
    }
    let body = bytes.len() - 8;
    let stored = u64::from_le_bytes(bytes[body..].try_into().expect("8 bytes"));
    let actual = checksum(&bytes[..body]);
    if stored != actual {
        return Err(format!("serialized state corrupted: checksum {actual:016x}, stored {stored:016x}"));
    }
    Ok(&bytes[HEADER..body])
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: &str = "{00000000-0000-0000-0000-000000000001}";

    #[test]
    fn envelope_rejects_every_corruption() {
        let payload = b"hello state".to_vec();
        let s = seal(G, &payload);
        assert_eq!(open(G, &s).unwrap(), &payload[..]);
        // every truncation
        for n in 0..s.len() {
            assert!(open(G, &s[..n]).is_err(), "truncated to {n} bytes accepted");
        }
        // every single-bit flip
        for i in 0..s.len() {
            let mut c = s.clone();
            c[i] ^= 0x10;
            assert!(open(G, &c).is_err(), "bit flip at byte {i} accepted");
        }
        let mut longer = s.clone();
        longer.push(0);
        assert!(open(G, &longer).unwrap_err().contains("length"));
        let other = "{00000000-0000-0000-0000-000000000002}";
        assert!(open(other, &s).unwrap_err().contains("expected model"));
    }
}
