//! FMU states: `fmi2GetFMUstate`/`fmi2SetFMUstate`/`fmi2FreeFMUstate` as clones of the
//! instance's [`Slave`], and their serialization.
//!
//! Serialized format, version 1 (all integers and floats little-endian, floats as IEEE-754
//! bits, so a state written by one process restores bit for bit in another):
//!
//! | field | bytes |
//! |---|---|
//! | magic `HPFMU2ST` | 8 |
//! | format version (u32) = 1 | 4 |
//! | total length of the blob, checksum included (u64) | 8 |
//! | GUID length (u16), GUID (UTF-8) | 2 + n |
//! | FMI state (u8), time, last successful time (f64) | 17 |
//! | experiment: start time, tolerance (f64), stop time defined (u8), stop time (f64) | 25 |
//! | flags: outputs stale, model initialized (u8 each) | 2 |
//! | reals (u32 count, f64 each), integers (u32 count, i32 each), booleans (u32 count, u8 each) | … |
//! | input derivatives (u32 count, f64 each) | … |
//! | model payload (u64 length, bytes of `Model::write_state`) | 8 + n |
//! | CRC-32 (IEEE) of every preceding byte (u32) | 4 |
//!
//! Restoring checks, in order: length, magic, version, total length, checksum, GUID, counts
//! against this model's variable table, then `Model::initialize` on the restored values and
//! `Model::read_state` on the payload. Any failure is `fmi2Error` with a message.

use super::guard::{Fail, FmiState, Outcome};
use super::instance::Instance;
use super::slave::Slave;
use super::types::fmi2Byte;
use crate::model::{Experiment, Values};

/// What an `fmi2FMUstate` points to.
pub struct Snapshot {
    pub guid: &'static str,
    pub identifier: &'static str,
    pub state: FmiState,
    pub slave: Slave,
    /// Serialized form, computed by `fmi2SerializedFMUstateSize` and reused by
    /// `fmi2SerializeFMUstate`.
    pub bytes: Option<Vec<u8>>,
}

pub const MAGIC: [u8; 8] = *b"HPFMU2ST";
pub const FORMAT_VERSION: u32 = 1;
/// Magic, version and total length: what must be there before anything else can be judged.
pub const PREAMBLE_LEN: usize = 8 + 4 + 8;

impl Instance {
    fn snapshot(&self) -> Snapshot {
        Snapshot {
            guid: self.slave.info.guid,
            identifier: self.slave.info.identifier,
            state: self.state,
            slave: self.slave.clone(),
            bytes: None,
        }
    }

    fn own<'a>(&self, snap: &'a Snapshot) -> Result<&'a Snapshot, Fail> {
        if snap.guid != self.slave.info.guid {
            return Err(Fail::rejected(format!(
                "the FMU state belongs to {} (GUID {}), not to {} (GUID {})",
                snap.identifier, snap.guid, self.slave.info.identifier, self.slave.info.guid
            )));
        }
        Ok(snap)
    }

    /// `fmi2GetFMUstate`: a new snapshot, or the old one overwritten when `*slot` holds one.
    pub fn get_fmu_state(&mut self, slot: &mut *mut Snapshot) -> Outcome {
        let snap = self.snapshot();
        match unsafe { slot.as_mut() } {
            Some(old) => *old = snap,
            None => *slot = Box::into_raw(Box::new(snap)),
        }
        Ok(())
    }

    /// `fmi2SetFMUstate`: the instance continues exactly from the snapshot, FMI state included.
    pub fn set_fmu_state(&mut self, snap: Option<&Snapshot>) -> Outcome {
        let snap = self.own(snap.ok_or_else(|| Fail::rejected("FMUstate is NULL"))?)?;
        self.slave = snap.slave.clone();
        self.state = snap.state;
        Ok(())
    }

    /// `fmi2FreeFMUstate`: frees `*slot` (NULL is a no-op) and sets it to NULL.
    pub fn free_fmu_state(&mut self, slot: &mut *mut Snapshot) -> Outcome {
        if !slot.is_null() {
            drop(unsafe { Box::from_raw(*slot) });
            *slot = std::ptr::null_mut();
        }
        Ok(())
    }

    pub fn serialized_fmu_state_size(&mut self, snap: Option<&mut Snapshot>, size: &mut usize) -> Outcome {
        let snap = snap.ok_or_else(|| Fail::rejected("FMUstate is NULL"))?;
        self.own(snap)?;
        *size = serialized(snap).len();
        Ok(())
    }

    pub fn serialize_fmu_state(&mut self, snap: Option<&mut Snapshot>, buf: &mut [fmi2Byte]) -> Outcome {
        let snap = snap.ok_or_else(|| Fail::rejected("FMUstate is NULL"))?;
        self.own(snap)?;
        let bytes = serialized(snap);
        if buf.len() < bytes.len() {
            return Err(Fail::rejected(format!(
                "size = {} is too small for the serialized state of {} bytes (fmi2SerializedFMUstateSize)",
                buf.len(),
                bytes.len()
            )));
        }
        for (d, s) in buf.iter_mut().zip(bytes) {
            *d = *s as fmi2Byte;
        }
        Ok(())
    }

    pub fn deserialize_fmu_state(&mut self, buf: &[fmi2Byte], slot: &mut *mut Snapshot) -> Outcome {
        // SAFETY: fmi2Byte is c_char, a byte of the same size and alignment as u8.
        let bytes = unsafe { std::slice::from_raw_parts(buf.as_ptr() as *const u8, buf.len()) };
        let snap = self.decode(bytes).map_err(|e| Fail::rejected(format!("serialized FMU state rejected: {e}")))?;
        *slot = Box::into_raw(Box::new(snap));
        Ok(())
    }

    /// Rebuild a snapshot of this instance's model from `bytes`.
    pub fn decode(&mut self, bytes: &[u8]) -> Result<Snapshot, String> {
        let info = self.slave.info;
        if bytes.len() < PREAMBLE_LEN {
            return Err(format!("truncated: {} bytes, the header alone has {PREAMBLE_LEN}", bytes.len()));
        }
        let mut r = Reader { bytes, pos: 0 };
        if r.take(8)? != MAGIC {
            return Err("not a serialized state of this FMU library (bad magic)".into());
        }
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!("format version {version} is not supported (this library reads {FORMAT_VERSION})"));
        }
        let total = r.u64()?;
        if total != bytes.len() as u64 {
            return Err(format!("{} bytes given, the header says {total} (truncated or padded)", bytes.len()));
        }
        let body_len = bytes.len().checked_sub(4).filter(|n| *n >= PREAMBLE_LEN).ok_or("truncated: no checksum")?;
        let stored = u32::from_le_bytes(bytes[body_len..].try_into().expect("4 bytes"));
        if crc32fast::hash(&bytes[..body_len]) != stored {
            return Err("corrupted (checksum mismatch)".into());
        }
        let mut r = Reader { bytes: &bytes[..body_len], pos: PREAMBLE_LEN };
        let n = r.u16()? as usize;
        let guid = std::str::from_utf8(r.take(n)?).map_err(|_| "GUID is not UTF-8")?;
        if guid != info.guid {
            return Err(format!(
                "it was written by a model with GUID {guid}, this instance is {} with GUID {}",
                info.identifier, info.guid
            ));
        }
        let state_byte = r.u8()?;
        let state = FmiState::from_u8(state_byte).ok_or_else(|| format!("invalid FMI state {state_byte}"))?;
        let time = r.f64()?;
        let last_successful_time = r.f64()?;
        let start_time = r.f64()?;
        let tolerance = r.f64()?;
        let stop_defined = r.flag()?;
        let stop = r.f64()?;
        let experiment = Experiment { start_time, tolerance, stop_time: stop_defined.then_some(stop) };
        let outputs_stale = r.flag()?;
        let initialized = r.flag()?;
        let values = Values {
            reals: r.vec(info.n_reals, "reals", Reader::f64)?,
            integers: r.vec(info.n_integers, "integers", Reader::i32)?,
            booleans: r.vec(info.n_booleans, "booleans", Reader::flag)?,
        };
        let ders = r.vec(info.n_reals, "input derivatives", Reader::f64)?;
        let payload_len = usize::try_from(r.u64()?).map_err(|_| "model payload length overflows")?;
        let payload = r.take(payload_len)?;
        if r.pos != body_len {
            return Err(format!("{} unexpected bytes after the model payload", body_len - r.pos));
        }
        if ![time, last_successful_time, start_time, tolerance].iter().all(|x| x.is_finite()) {
            return Err("non-finite time or tolerance".into());
        }

        let mut model = self.slave.model.fresh();
        if initialized {
            model
                .initialize(&values, &experiment, &mut self.log)
                .map_err(|e| format!("the restored parameters are rejected: {}", e.message))?;
            model.read_state(payload).map_err(|e| format!("the model state is rejected: {}", e.message))?;
        } else if !payload.is_empty() {
            return Err("model payload present for an uninitialized model".into());
        }
        let ders_active = ders.iter().any(|d| *d != 0.0);
        let scratch = values.clone();
        Ok(Snapshot {
            guid: info.guid,
            identifier: info.identifier,
            state,
            slave: Slave {
                info,
                values,
                ders,
                ders_active,
                experiment,
                time,
                last_successful_time,
                model,
                outputs_stale,
                init_cache: None,
                scratch,
            },
            bytes: None,
        })
    }
}

/// The serialized form of `snap`, computed once.
fn serialized(snap: &mut Snapshot) -> &[u8] {
    if snap.bytes.is_none() {
        snap.bytes = Some(encode(snap));
    }
    snap.bytes.as_deref().expect("just computed")
}

/// Serialize `snap` (format in the module documentation).
pub fn encode(snap: &Snapshot) -> Vec<u8> {
    let s = &snap.slave;
    let mut out = Vec::with_capacity(256 + 9 * s.values.reals.len() * 2);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&0u64.to_le_bytes()); // total length, patched below
    let guid = snap.guid.as_bytes();
    out.extend_from_slice(&(guid.len() as u16).to_le_bytes());
    out.extend_from_slice(guid);
    out.push(snap.state as u8);
    for x in [s.time, s.last_successful_time, s.experiment.start_time, s.experiment.tolerance] {
        out.extend_from_slice(&x.to_le_bytes());
    }
    out.push(s.experiment.stop_time.is_some() as u8);
    out.extend_from_slice(&s.experiment.stop_time.unwrap_or(0.0).to_le_bytes());
    out.push(s.outputs_stale as u8);
    out.push(s.model.is_initialized() as u8);
    out.extend_from_slice(&(s.values.reals.len() as u32).to_le_bytes());
    s.values.reals.iter().for_each(|x| out.extend_from_slice(&x.to_le_bytes()));
    out.extend_from_slice(&(s.values.integers.len() as u32).to_le_bytes());
    s.values.integers.iter().for_each(|x| out.extend_from_slice(&x.to_le_bytes()));
    out.extend_from_slice(&(s.values.booleans.len() as u32).to_le_bytes());
    s.values.booleans.iter().for_each(|b| out.push(*b as u8));
    out.extend_from_slice(&(s.ders.len() as u32).to_le_bytes());
    s.ders.iter().for_each(|x| out.extend_from_slice(&x.to_le_bytes()));
    let mut payload = Vec::new();
    s.model.write_state(&mut payload);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let total = (out.len() + 4) as u64;
    out[12..20].copy_from_slice(&total.to_le_bytes());
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// Cursor over a blob; every read fails cleanly past the end.
struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|e| *e <= self.bytes.len()).ok_or("truncated")?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        Ok(self.take(N)?.try_into().expect("N bytes"))
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.array::<1>()?[0])
    }
    fn u16(&mut self) -> Result<u16, String> {
        Ok(u16::from_le_bytes(self.array()?))
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    fn flag(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("invalid boolean byte {b}")),
        }
    }
    /// A counted array that must have exactly `n` elements (this model's store size).
    fn vec<T>(&mut self, n: usize, what: &str, read: fn(&mut Self) -> Result<T, String>) -> Result<Vec<T>, String> {
        let count = self.u32()? as usize;
        if count != n {
            return Err(format!("{count} {what}, this model has {n}"));
        }
        (0..n).map(|_| read(self)).collect()
    }
}
