//! The byte layout of the one state format: little-endian primitives written by [`StateWriter`]
//! and read back, with a bounds check on every read, by [`StateReader`], and the FNV-1a checksum.
//!
//! Owns: the primitives only. Every saved state is made of them: the FMU layer's envelope and
//! variable values, and the models' own parts (the servicer's loop, the
//! emulator's filter and delay line). Uses nothing of the crate, so the physics can save itself
//! without knowing the FMI layer.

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

#[cfg(test)]
mod tests {
    use super::*;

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
}
