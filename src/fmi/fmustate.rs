//! Saved FMU states: what `fmi2GetFMUstate` hands out as an opaque pointer,
//! and their serialised form.
//!
//! A saved state is the simulation's [`SimState`] plus what the FMI layer
//! itself needs to continue from it: the FMI state (stepComplete,
//! initializationMode, …), whether the model had terminated, the stop time,
//! and the GUID of the FMU it belongs to.
//!
//! Blob layout (little-endian): `b"RFMUFMI2"`, u32 version, u8 FMI-state
//! code, u8 flags (bit 0 terminated, bit 1 stop time defined), f64 stop time,
//! u16 GUID length, the GUID (UTF-8), u64 length of the simulation blob, the
//! simulation blob ([`SimState::to_bytes`], itself versioned).

use super::machine::FmiState;
use crate::simulation::{SimState, StateError};

/// Marks live [`SavedState`]s (first field), to catch a wrong pointer.
const MAGIC: u64 = u64::from_le_bytes(*b"RFMUSAVE");
const MARKER: &[u8; 8] = b"RFMUFMI2";
/// Version of the FMI-layer blob written by this build.
pub const BLOB_VERSION: u32 = 1;

/// Why a saved state or a blob cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FmuStateError {
    /// The pointer is NULL.
    #[error("the FMU state is NULL")]
    Null,
    /// The pointer does not lead to a state made by this library.
    #[error("the FMU state pointer {0:#x} does not point to a state made by this FMU (already freed, or from another library)")]
    NotOurs(usize),
    /// The blob does not start with the marker.
    #[error("the serialised state is not a railfmu FMU state ({0} bytes, bad marker)")]
    Marker(usize),
    /// The blob was written by another version of this layer.
    #[error("serialised FMU-state format version {found}, this FMU reads version {expected}")]
    Version {
        /// Version in the blob.
        found: u32,
        /// Version read by this build.
        expected: u32,
    },
    /// The blob is shorter or longer than its contents.
    #[error("the serialised state has {found} bytes, its header announces {expected}")]
    Length {
        /// Bytes present.
        found: usize,
        /// Bytes announced (so far as the header could be read).
        expected: usize,
    },
    /// An FMI-state code that does not exist, or a state that cannot be saved.
    #[error("the serialised state has the invalid FMI state code {0}")]
    FmiStateCode(u8),
    /// The GUID is not UTF-8.
    #[error("the serialised state's GUID is not UTF-8")]
    Guid,
    /// The state was saved by another FMU.
    #[error("the state belongs to the FMU with GUID {found}, this instance is {expected}")]
    OtherFmu {
        /// GUID in the state.
        found: String,
        /// GUID of this instance.
        expected: String,
    },
    /// The simulation part is damaged.
    #[error("{0}")]
    Simulation(#[from] StateError),
}

/// A saved FMU state. `#[repr(C)]` with the marker first, so that a pointer
/// can be checked before the rest is touched.
#[repr(C)]
#[derive(Debug, Clone, PartialEq)]
pub struct SavedState {
    magic: u64,
    /// GUID of the FMU it was taken from.
    pub guid: String,
    /// FMI state at the time it was taken.
    pub fmi_state: FmiState,
    /// Whether the model had terminated (a step returned fmi2Discard).
    pub terminated: bool,
    /// Stop time from `fmi2SetupExperiment`, if one was defined.
    pub stop_time: Option<f64>,
    /// The simulation's state.
    pub sim: SimState,
}

impl SavedState {
    /// A saved state.
    pub fn new(guid: &str, fmi_state: FmiState, terminated: bool, stop_time: Option<f64>, sim: SimState) -> SavedState {
        SavedState { magic: MAGIC, guid: guid.to_string(), fmi_state, terminated, stop_time, sim }
    }

    /// Hands the state to the host.
    pub fn into_handle(self: Box<Self>) -> *mut std::ffi::c_void {
        Box::into_raw(self).cast()
    }

    /// The state behind a handle made by [`SavedState::into_handle`].
    ///
    /// A NULL pointer, a misaligned one and one whose first word is not the
    /// marker are refused. A pointer to freed or unmapped memory cannot be
    /// detected and is undefined behaviour, as in any C library.
    ///
    /// # Safety
    /// `h` is NULL or points to at least 8 readable bytes; if those hold the
    /// marker it is a live handle from [`SavedState::into_handle`], not used
    /// elsewhere for the lifetime `'a`.
    pub unsafe fn from_handle<'a>(h: *mut std::ffi::c_void) -> Result<&'a mut SavedState, FmuStateError> {
        if h.is_null() {
            return Err(FmuStateError::Null);
        }
        let p = h.cast::<SavedState>();
        if !p.is_aligned() {
            return Err(FmuStateError::NotOurs(h as usize));
        }
        // SAFETY: aligned, non-NULL; readable by the caller's promise.
        let magic = unsafe { std::ptr::read(p.cast::<u64>()) };
        if magic != MAGIC {
            return Err(FmuStateError::NotOurs(h as usize));
        }
        // SAFETY: the marker says it is a live SavedState.
        Ok(unsafe { &mut *p })
    }

    /// Frees a handle made by [`SavedState::into_handle`].
    ///
    /// # Safety
    /// As for [`SavedState::from_handle`]; the handle is not used afterwards.
    pub unsafe fn free_handle(h: *mut std::ffi::c_void) -> Result<(), FmuStateError> {
        // SAFETY: forwarded.
        let s = unsafe { SavedState::from_handle(h)? };
        s.magic = 0; // a second free of the same pointer is then refused (while the memory is not reused)
        // SAFETY: the handle came from Box::into_raw and is given up by the caller.
        drop(unsafe { Box::from_raw(s as *mut SavedState) });
        Ok(())
    }

    /// Refuses a state taken from another FMU.
    pub fn check_guid(&self, guid: &str) -> Result<(), FmuStateError> {
        if self.guid == guid { Ok(()) } else { Err(FmuStateError::OtherFmu { found: self.guid.clone(), expected: guid.to_string() }) }
    }

    /// The blob.
    pub fn to_bytes(&self) -> Vec<u8> {
        let sim = self.sim.to_bytes();
        let guid = self.guid.as_bytes();
        let guid_len = u16::try_from(guid.len()).expect("a GUID is short");
        let mut out = Vec::with_capacity(40 + guid.len() + sim.len());
        out.extend_from_slice(MARKER);
        out.extend_from_slice(&BLOB_VERSION.to_le_bytes());
        out.push(self.fmi_state.code());
        out.push(u8::from(self.terminated) | (u8::from(self.stop_time.is_some()) << 1));
        out.extend_from_slice(&self.stop_time.unwrap_or(0.0).to_le_bytes());
        out.extend_from_slice(&guid_len.to_le_bytes());
        out.extend_from_slice(guid);
        out.extend_from_slice(&(sim.len() as u64).to_le_bytes());
        out.extend_from_slice(&sim);
        out
    }

    /// Reads a blob written by [`SavedState::to_bytes`].
    pub fn from_bytes(b: &[u8]) -> Result<SavedState, FmuStateError> {
        if b.len() < 12 || &b[..8] != MARKER {
            return Err(FmuStateError::Marker(b.len()));
        }
        let mut r = Reader { b, at: 8 };
        let version = u32::from_le_bytes(r.take()?);
        if version != BLOB_VERSION {
            return Err(FmuStateError::Version { found: version, expected: BLOB_VERSION });
        }
        let [code] = r.take()?;
        let fmi_state = match FmiState::from_code(code) {
            Some(s) if s != FmiState::Error && s != FmiState::Fatal => s,
            _ => return Err(FmuStateError::FmiStateCode(code)),
        };
        let [flags] = r.take()?;
        let stop = f64::from_le_bytes(r.take()?);
        let guid_len = u16::from_le_bytes(r.take()?) as usize;
        let guid = std::str::from_utf8(r.slice(guid_len)?).map_err(|_| FmuStateError::Guid)?.to_string();
        let sim_len = u64::from_le_bytes(r.take()?);
        let expected = usize::try_from(sim_len).ok().and_then(|l| l.checked_add(r.at));
        if expected != Some(b.len()) {
            return Err(FmuStateError::Length { found: b.len(), expected: expected.unwrap_or(usize::MAX) });
        }
        let sim = SimState::from_bytes(&b[r.at..])?;
        Ok(SavedState::new(&guid, fmi_state, flags & 1 != 0, (flags & 2 != 0).then_some(stop), sim))
    }
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn slice(&mut self, n: usize) -> Result<&[u8], FmuStateError> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.b.len());
        let end = end.ok_or(FmuStateError::Length { found: self.b.len(), expected: self.at.saturating_add(n) })?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }

    fn take<const N: usize>(&mut self) -> Result<[u8; N], FmuStateError> {
        Ok(self.slice(N)?.try_into().expect("N bytes"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> SavedState {
        let sim = SimState {
            time: 0.25,
            distance: 7.5,
            x: vec![1e-3, -2e-4],
            values: vec![30.0, 0.0, 1.0],
            history: vec![(0.0, 1e-3)],
            tolerance: None,
            initialized: true,
            step_size: 0.0,
        };
        SavedState::new("{abc}", FmiState::StepComplete, false, Some(2.0), sim)
    }

    #[test]
    fn blobs_round_trip_exactly() {
        let s = sample();
        assert_eq!(SavedState::from_bytes(&s.to_bytes()).unwrap(), s);
        let t = SavedState::new("{abc}", FmiState::StepFailed, true, None, s.sim.clone());
        assert_eq!(SavedState::from_bytes(&t.to_bytes()).unwrap(), t);
    }

    #[test]
    fn damaged_blobs_are_refused_with_a_reason() {
        let b = sample().to_bytes();
        assert_eq!(SavedState::from_bytes(b"nonsense").unwrap_err(), FmuStateError::Marker(8));
        assert!(matches!(SavedState::from_bytes(&b[..b.len() - 1]), Err(FmuStateError::Length { .. })));
        assert!(matches!(SavedState::from_bytes(&b[..20]), Err(FmuStateError::Length { .. })));
        let mut long = b.clone();
        long.push(0);
        assert!(matches!(SavedState::from_bytes(&long), Err(FmuStateError::Length { .. })));
        let mut v = b.clone();
        v[8] = 7;
        assert_eq!(SavedState::from_bytes(&v).unwrap_err(), FmuStateError::Version { found: 7, expected: 1 });
        let mut c = b.clone();
        c[12] = FmiState::Error.code();
        assert!(matches!(SavedState::from_bytes(&c), Err(FmuStateError::FmiStateCode(_))));
        // Damage inside the simulation part is reported by the simulation.
        let mut s = b.clone();
        let n = s.len();
        s[n - sample().sim.to_bytes().len() + 8] = 9;
        assert!(matches!(SavedState::from_bytes(&s), Err(FmuStateError::Simulation(StateError::Version { .. }))));
    }

    #[test]
    fn handles_are_checked() {
        let h = Box::new(sample()).into_handle();
        // SAFETY: a live handle.
        unsafe {
            assert_eq!(SavedState::from_handle(h).unwrap().guid, "{abc}");
            SavedState::free_handle(h).unwrap();
            assert_eq!(SavedState::from_handle(std::ptr::null_mut()).unwrap_err(), FmuStateError::Null);
        }
        let mut not_ours = [0u64; 4];
        // SAFETY: readable memory without the marker.
        let e = unsafe { SavedState::from_handle(not_ours.as_mut_ptr().cast()) }.unwrap_err();
        assert!(matches!(e, FmuStateError::NotOurs(_)));
    }

    #[test]
    fn states_of_another_fmu_are_refused() {
        let e = sample().check_guid("{other}").unwrap_err();
        assert!(e.to_string().contains("{abc}") && e.to_string().contains("{other}"));
    }
}
