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
//! The same [`StateWriter`] / [`StateReader`] write every model's part and the snapshots of the
//! closed loop used without FMI (`crate::servicer`): there is one state format.

use super::variables::{Value, VarType};

/// First bytes of every serialized state.
pub const MAGIC: &[u8; 8] = b"FFSFMU2S";
/// Bumped whenever the layout of the envelope or of the layer's part changes.
pub const FORMAT_VERSION: u32 = 2;
const GUID_LEN: usize = 38;
const HEADER: usize = 8 + 4 + GUID_LEN + 8;

/// Appends primitive values in a fixed little-endian layout.
#[derive(Debug, Default)]
pub struct StateWriter {
    buf: Vec<u8>,
}

impl StateWriter {
    pub fn new() -> Self {
        Self::default()
    }
    pub fn f64(&mut self, x: f64) {
        self.buf.extend_from_slice(&x.to_bits().to_le_bytes());
    }
    pub fn f64s(&mut self, xs: &[f64]) {
        self.u64(xs.len() as u64);
        for x in xs {
            self.f64(*x);
        }
    }
    pub fn u64(&mut self, x: u64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn i32(&mut self, x: i32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn u8(&mut self, x: u8) {
        self.buf.push(x);
    }
    pub fn bool(&mut self, x: bool) {
        self.buf.push(u8::from(x));
    }
    pub fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.buf.extend_from_slice(s.as_bytes());
    }
    /// A value of a variable, in the layout of its type (the type itself is not written: the
    /// reader knows it from the variable table).
    pub fn value(&mut self, v: &Value) {
        match v {
            Value::Real(x) => self.f64(*x),
            Value::Integer(i) => self.i32(*i),
            Value::Boolean(b) => self.bool(*b),
            Value::String(s) => self.str(s),
        }
    }
    pub fn len(&self) -> usize {
        self.buf.len()
    }
    pub fn is_empty(&self) -> bool {
        self.buf.is_empty()
    }
    pub fn into_bytes(self) -> Vec<u8> {
        self.buf
    }
}

/// Reads what a [`StateWriter`] wrote; every read checks the remaining length.
#[derive(Debug)]
pub struct StateReader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    pub fn new(buf: &'a [u8]) -> Self {
        StateReader { buf, pos: 0 }
    }
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let rest = self.buf.len() - self.pos;
        if rest < n {
            return Err(format!(
                "state too short: expected {n} more bytes for {what} at offset {}, found {rest}",
                self.pos
            ));
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        let b = self.take(8, "a Real")?;
        Ok(f64::from_bits(u64::from_le_bytes(b.try_into().expect("8 bytes"))))
    }
    /// Reads a slice written by [`StateWriter::f64s`] into `out`, whose length it must have.
    pub fn f64s_into(&mut self, out: &mut [f64]) -> Result<(), String> {
        let n = self.u64()?;
        if n != out.len() as u64 {
            return Err(format!("state array length: expected {}, found {n}", out.len()));
        }
        for x in out {
            *x = self.f64()?;
        }
        Ok(())
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        let b = self.take(8, "a u64")?;
        Ok(u64::from_le_bytes(b.try_into().expect("8 bytes")))
    }
    pub fn i32(&mut self) -> Result<i32, String> {
        let b = self.take(4, "an Integer")?;
        Ok(i32::from_le_bytes(b.try_into().expect("4 bytes")))
    }
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1, "a byte")?[0])
    }
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("state Boolean: expected 0 or 1, found {b}")),
        }
    }
    pub fn string(&mut self) -> Result<String, String> {
        let n = self.u64()?;
        let n = usize::try_from(n).map_err(|_| format!("state string length {n} too large"))?;
        let b = self.take(n, "a String")?;
        String::from_utf8(b.to_vec()).map_err(|e| format!("state String is not UTF-8: {e}"))
    }
    /// Reads a value of type `ty` written by [`StateWriter::value`].
    pub fn value(&mut self, ty: VarType) -> Result<Value, String> {
        Ok(match ty {
            VarType::Real => Value::Real(self.f64()?),
            VarType::Integer => Value::Integer(self.i32()?),
            VarType::Boolean => Value::Boolean(self.bool()?),
            VarType::String => Value::String(self.string()?),
        })
    }
    /// Fails unless everything was read.
    pub fn finish(&self) -> Result<(), String> {
        let rest = self.buf.len() - self.pos;
        if rest != 0 {
            return Err(format!("state has {rest} unread bytes at offset {}", self.pos));
        }
        Ok(())
    }
}

/// FNV-1a, 64 bit.
pub fn checksum(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x100000001b3);
    }
    h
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
    fn writer_reader_round_trip() {
        let mut w = StateWriter::new();
        w.f64(-0.0);
        w.f64s(&[1.5, f64::MIN_POSITIVE]);
        w.i32(-7);
        w.bool(true);
        w.str("résumé");
        let b = w.into_bytes();
        let mut r = StateReader::new(&b);
        assert_eq!(r.f64().unwrap().to_bits(), (-0.0f64).to_bits());
        let mut a = [0.0; 2];
        r.f64s_into(&mut a).unwrap();
        assert_eq!(a, [1.5, f64::MIN_POSITIVE]);
        assert_eq!(r.i32().unwrap(), -7);
        assert!(r.bool().unwrap());
        assert_eq!(r.string().unwrap(), "résumé");
        r.finish().unwrap();
        assert!(r.u8().unwrap_err().contains("too short"));
    }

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
