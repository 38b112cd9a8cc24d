//! Self-contained bytes for serialized FMU states: little-endian numbers behind a header with a
//! magic, the format version and the GUID, and a 64-bit FNV-1a checksum of everything before it
//! at the end. Reading checks the checksum first and is bounds-checked: corrupt or truncated
//! bytes give an error, never a crash.

use crate::error::StateError;

/// Magic at the start of every serialized state.
pub const MAGIC: &[u8; 8] = b"INVSIMST";
/// Format version of the serialized state.
pub const VERSION: u32 = 2;

/// Builds serialized bytes.
#[derive(Default)]
pub struct Writer {
    pub bytes: Vec<u8>,
}

impl Writer {
    pub fn header(guid: &str) -> Self {
        let mut w = Writer::default();
        w.bytes.extend_from_slice(MAGIC);
        w.u32(VERSION);
        w.str(guid);
        w
    }
    pub fn u32(&mut self, v: u32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f64(&mut self, v: f64) {
        self.bytes.extend_from_slice(&v.to_bits().to_le_bytes());
    }
    pub fn bool(&mut self, v: bool) {
        self.bytes.push(u8::from(v));
    }
    pub fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.bytes.extend_from_slice(s.as_bytes());
    }
    pub fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        for x in v {
            self.f64(*x);
        }
    }
    /// The bytes with their checksum appended.
    pub fn finish(mut self) -> Vec<u8> {
        let sum = fnv1a(&self.bytes);
        self.u64(sum);
        self.bytes
    }
}

/// 64-bit FNV-1a hash.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Reads serialized bytes.
pub struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    /// Check the header: magic, version and GUID.
    pub fn open(bytes: &'a [u8], guid: &str) -> Result<Self, StateError> {
        if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
            return Err(StateError::BadMagic);
        }
        if bytes.len() < MAGIC.len() + 12 + 8 {
            return Err(StateError::TooShort { bytes: bytes.len() });
        }
        let mut v = [0u8; 4];
        v.copy_from_slice(&bytes[MAGIC.len()..MAGIC.len() + 4]);
        let v = u32::from_le_bytes(v);
        if v != VERSION {
            return Err(StateError::Version {
                found: v,
                expected: VERSION,
            });
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let mut s = [0u8; 8];
        s.copy_from_slice(sum);
        if u64::from_le_bytes(s) != fnv1a(body) {
            return Err(StateError::Checksum { bytes: bytes.len() });
        }
        let mut r = Reader {
            bytes: body,
            pos: MAGIC.len(),
        };
        r.u32()?;
        let g = r.str()?;
        if g != guid {
            return Err(StateError::OtherFmu {
                found: g,
                expected: guid.to_string(),
            });
        }
        Ok(r)
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], StateError> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or(StateError::Truncated {
                need: n,
                at: self.pos,
                have: self.bytes.len(),
            })?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    pub fn u32(&mut self) -> Result<u32, StateError> {
        let b = self.take(4)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
    pub fn u64(&mut self) -> Result<u64, StateError> {
        let b = self.take(8)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(u64::from_le_bytes(a))
    }
    pub fn f64(&mut self) -> Result<f64, StateError> {
        Ok(f64::from_bits(self.u64()?))
    }
    pub fn bool(&mut self) -> Result<bool, StateError> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(StateError::Corrupt(format!("boolean byte {b}"))),
        }
    }
    pub fn str(&mut self) -> Result<String, StateError> {
        let n = self.u64()?;
        let n = usize::try_from(n).map_err(|_| StateError::Corrupt("string length".into()))?;
        let b = self.take(n)?;
        String::from_utf8(b.to_vec()).map_err(|_| StateError::Corrupt("string not UTF-8".into()))
    }
    pub fn f64s(&mut self) -> Result<Vec<f64>, StateError> {
        let n = self.u64()?;
        if n > (self.bytes.len() as u64) / 8 {
            return Err(StateError::Corrupt(format!("{n} numbers announced")));
        }
        (0..n).map(|_| self.f64()).collect()
    }
    /// All bytes consumed?
    pub fn finish(&self) -> Result<(), StateError> {
        if self.pos == self.bytes.len() {
            Ok(())
        } else {
            Err(StateError::Corrupt(format!(
                "{} trailing bytes",
                self.bytes.len() - self.pos
            )))
        }
    }
}
