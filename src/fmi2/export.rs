//! The generic FMI 2.0 functions behind [`export_fmi2!`](crate::export_fmi2): pointer and
//! argument checks, the call-sequence check, and a panic guard around every body, so that a bad
//! call gets `fmi2Error` with a logged reason and a panic becomes `fmi2Fatal`, never an unwind
//! into the host.

#![allow(clippy::missing_safety_doc)]

use std::cell::Cell;
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe, UnwindSafe};
use std::ptr;
use std::sync::{Once, OnceLock};

use super::abi::*;
pub use super::instance::Mode;
use super::instance::{mask, Head, Instance, Outcome, Snapshot, Tag, INSTANCE_MAGIC, STATE_MAGIC};
use super::{guid, guid_text, interface_hash};
use crate::model::Model;

use fmi2Status::*;

/// An `fmi2FMUstate`: the tag (which FMU made it) and the saved data. The instance that
/// allocated it lists it and frees it at the latest in `fmi2FreeInstance`.
#[repr(C)]
struct SavedState<M: Model> {
    tag: Tag,
    snapshot: Snapshot<M>,
}

/// First bytes of every serialized exosim FMU state.
pub const SERIALIZED_MAGIC: &[u8; 8] = b"exosimSS";
/// Version of the serialized-state format: the header is [`SERIALIZED_MAGIC`], this version
/// (u16, little endian) and the FMU's 16-byte interface hash (little endian, the GUID's
/// number); the body is the saved data in the `postcard` encoding (every `f64` as its 8 bytes,
/// so every value, NaN and infinities included, round-trips bit for bit). Version 1 lacked the
/// input derivatives, version 2 the HydraulicCylinder's stored parameter factors.
pub const SERIALIZED_VERSION: u16 = 3;
const HEADER_LEN: usize = 8 + 2 + 16;

/// The tag of model `M`'s instances or states.
fn tag_of<M: Model>(magic: u64) -> Tag {
    Tag::of::<M>(magic)
}

/// The text of a panic whose payload is neither `&str` nor `String`.
const UNKNOWN_PANIC: &str = "unknown panic";

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| UNKNOWN_PANIC.into())
}

// What the panic hook needs to know of a thread: how many of its FMI calls are inside
// [`catch_panic`] now, and the message and location of the last panic caught inside one. On
// targets with native thread-locals (Linux) the two `Cell`s without a destructor are plain
// thread-local statics, read and written at every FMI call without the state check (and lazy
// destructor registration) of a thread-local with a destructor, and they stay readable while
// the thread's other locals are destroyed (elsewhere, as in the Windows binaries, they live
// under OS keys and are read through `try_with`, [`tls_get`]); the message, which has a
// destructor, is touched only when a panic was recorded. The per-call bookkeeping this replaced
// took about 7 % of the PID's 1 ms step (`step_probe`; criterion does not resolve the gain on
// this machine).
thread_local! {
    static FMI_DEPTH: Cell<u32> = const { Cell::new(0) };
    static PANIC_RECORDED: Cell<bool> = const { Cell::new(false) };
    static CAUGHT_PANIC: Cell<Option<CaughtPanic>> = const { Cell::new(None) };
}

/// A panic's message and its location (` (at file:line)`, empty when unknown), as the hook saw
/// it.
type CaughtPanic = (String, String);

/// The panic hook's installation (once per binary, [`install_panic_hook`]).
static HOOK: Once = Once::new();

/// The hook that was there before ours, which panics outside FMI calls go to (a hook a Rust
/// host set before ours stays here for the life of the program). Kept in a static rather than
/// captured by our hook, [`fmi_panic_hook`], a function that takes no heap memory: a host that
/// unloads the FMU's binary (`dlclose`, which unmaps it unless a thread-local destructor was
/// registered, here only after a recorded panic) would lose that memory (valgrind: 16 bytes
/// definitely lost per binary). The default hook, which std's `take_hook` returns before ours is
/// set, takes none either (a function in std's current code).
type PanicHook = Box<dyn Fn(&std::panic::PanicHookInfo<'_>) + Sync + Send + 'static>;
static PREVIOUS_HOOK: OnceLock<PanicHook> = OnceLock::new();

/// Reads a flag or counter of the thread; the default where the thread-local is not accessible
/// (on targets without native thread-locals, during or after its destruction), never a panic.
fn tls_get<T: Copy>(key: &'static std::thread::LocalKey<Cell<T>>, default: T) -> T {
    key.try_with(Cell::get).unwrap_or(default)
}

/// Sets a flag or counter of the thread where it is accessible (see [`tls_get`]).
fn tls_set<T: Copy>(key: &'static std::thread::LocalKey<Cell<T>>, value: T) {
    let _ = key.try_with(|c| c.set(value));
}

/// Installs (once per binary) the panic hook: a panic inside an FMI call prints nothing on the
/// host's stderr (not even with `RUST_BACKTRACE` set); its message and location are kept for
/// the instance's logger. Panics outside FMI calls go to the hook that was there before.
///
/// Each FMU binary has its own copy of the standard library, and so its own hook: a C, Python or
/// Rust host that loads the FMU's binary keeps its hook. A Rust program that links a model
/// in-process (the tests) shares one hook with it: this one wraps the hook installed before
/// the first FMI call (one set later replaces it). A panic while unwinding (a `Drop` that
/// panics) aborts the process, as Rust always does.
fn install_panic_hook() {
    HOOK.call_once(|| {
        PREVIOUS_HOOK.get_or_init(std::panic::take_hook);
        std::panic::set_hook(Box::new(fmi_panic_hook));
    });
}

/// The panic hook of [`install_panic_hook`]: a panic inside an FMI call of this thread is
/// recorded for [`catch_panic`], any other goes to the hook that was there before.
fn fmi_panic_hook(info: &std::panic::PanicHookInfo<'_>) {
    if tls_get(&FMI_DEPTH, 0) == 0 {
        // Always set: `install_panic_hook` sets it before this hook.
        if let Some(previous) = PREVIOUS_HOOK.get() {
            previous(info);
        }
        return;
    }
    let location = info
        .location()
        .map(|l| format!(" (at {}:{})", l.file(), l.line()))
        .unwrap_or_default();
    let caught = (panic_text(info.payload()), location);
    // Not kept (the message then comes from the payload, without its location) when the
    // thread's locals with destructors are gone: a call from another thread-local's destructor.
    if CAUGHT_PANIC.try_with(|c| c.replace(Some(caught))).is_ok() {
        tls_set(&PANIC_RECORDED, true);
    }
}

/// Runs `f`, turning a panic into `Err` with its message and location (logged by the caller,
/// never printed).
fn catch_panic<R>(f: impl FnOnce() -> R + UnwindSafe) -> Result<R, String> {
    // `set_hook` may not be called while this thread unwinds (a host calling from a `Drop`).
    if !HOOK.is_completed() && !std::thread::panicking() {
        install_panic_hook();
    }
    let depth = tls_get(&FMI_DEPTH, 0);
    tls_set(&FMI_DEPTH, depth + 1);
    let result = catch_unwind(f);
    tls_set(&FMI_DEPTH, depth);
    // The hook's record of a panic caught here; the outermost call also drops a stale one (a
    // panic the model caught itself).
    let recorded = if tls_get(&PANIC_RECORDED, false) && (result.is_err() || depth == 0) {
        tls_set(&PANIC_RECORDED, false);
        CAUGHT_PANIC.try_with(Cell::take).ok().flatten()
    } else {
        None
    };
    result.map_err(|payload| {
        let text = panic_text(&*payload);
        // A payload's destructor may panic too; here, outside `catch_unwind`, that would abort
        // the host. Leaked instead: one payload per caught panic (a model bug), each of which
        // ends its instance or its fmi2Instantiate or fmi2FreeInstance call.
        std::mem::forget(payload);
        // A record is this panic's only if it has its message: a panic that skipped the hook
        // (`resume_unwind`) after one the model caught itself in the same call would otherwise
        // be reported with the caught one's message (one with the same message lends its
        // location, which is why payloads without a text never match; a panic caught by a
        // `Drop` while this one unwound leaves this one without).
        match recorded {
            Some((message, location)) if message == text && text != UNKNOWN_PANIC => {
                message + &location
            }
            _ => text,
        }
    })
}

/// Runs `body` on the instance behind `c` after the null and call-sequence checks.
unsafe fn guarded<M: Model>(
    c: fmi2Component,
    function: &str,
    allowed: u32,
    body: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    // SAFETY: a non-null component was returned by fmi2Instantiate of an exosim FMU (the
    // standard allows no other), and every exosim instance starts with a `Head` (#[repr(C)]).
    let head = unsafe { &*(c as *const Head) };
    if head.tag != tag_of::<M>(INSTANCE_MAGIC) {
        if head.tag.magic == INSTANCE_MAGIC {
            head.log(
                fmi2Error,
                "logStatusError",
                &format!(
                    "{function}: the component is an instance of another FMU (GUID {}), not of {} \
                     {}",
                    guid_text(head.tag.interface),
                    M::INFO.name,
                    guid::<M>()
                ),
            );
        }
        return fmi2Error;
    }
    // SAFETY: the tag says it is an instance of this FMU, made by `instantiate::<M>`.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if inst.data.mode == Mode::Fatal {
        inst.log(
            fmi2Fatal,
            "logStatusFatal",
            &format!(
                "{function}: the instance had a fatal error; only fmi2FreeInstance is allowed"
            ),
        );
        return fmi2Fatal;
    }
    if let Err(e) = inst.check_mode(function, allowed) {
        inst.log(fmi2Error, "logStatusError", &e);
        return fmi2Error;
    }
    if inst.category_at_enabled(super::LOG_CALLS) {
        inst.log(fmi2OK, "logCalls", function);
    }
    match catch_panic(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(status)) => status,
        Ok(Err(reason)) => {
            inst.log(fmi2Error, "logStatusError", &reason);
            fmi2Error
        }
        Err(panic) => {
            inst.data.mode = Mode::Fatal;
            inst.log(
                fmi2Fatal,
                "logStatusFatal",
                &format!("{function}: internal error (panic): {panic}"),
            );
            fmi2Fatal
        }
    }
}

/// A slice from a C array; `n == 0` gives an empty slice whatever the pointer.
unsafe fn arr<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!(
            "{what} is a null pointer but n = {n} values were announced"
        ));
    }
    // SAFETY: the caller promises `n` readable values, as the FMI standard requires.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from a C array.
unsafe fn arr_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!(
            "{what} is a null pointer but n = {n} values were announced"
        ));
    }
    // SAFETY: as for `arr`, with writable memory.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

fn out_ptr<T>(p: *mut T, what: &str) -> Result<(), String> {
    if p.is_null() {
        return Err(format!("{what} is a null pointer"));
    }
    Ok(())
}

/// `fmi2GetTypesPlatform`.
pub extern "C" fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr().cast()
}

/// `fmi2GetVersion`.
pub extern "C" fn get_version() -> *const c_char {
    fmi2Version.as_ptr().cast()
}

/// `fmi2SetDebugLogging`.
pub unsafe extern "C" fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetDebugLogging", mask::ANY, |inst| {
        let ptrs = arr(categories, n, "fmi2SetDebugLogging: categories")?;
        let mut names = Vec::with_capacity(n);
        for &p in ptrs {
            if p.is_null() {
                return Err("fmi2SetDebugLogging: a category is a null pointer".into());
            }
            names.push(CStr::from_ptr(p));
        }
        inst.set_debug_logging(on != fmi2False, &names)
    })
}

/// `fmi2Instantiate`: requires a logger, a non-empty instance name and this FMU's GUID.
pub unsafe extern "C" fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: c_int,
    fmu_guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return ptr::null_mut();
    }
    // SAFETY: a non-null callbacks pointer points to the host's struct (the standard's rule).
    let callbacks = unsafe { *functions };
    let Some(logger) = callbacks.logger else {
        return ptr::null_mut();
    };
    let env = callbacks.componentEnvironment;
    let name = if instance_name.is_null() {
        c""
    } else {
        // SAFETY: a non-null instance name is a C string (the standard's rule).
        unsafe { CStr::from_ptr(instance_name) }
    };
    let complain = |status: fmi2Status, category: &CStr, msg: &str| {
        let text = std::ffi::CString::new(msg.replace('\0', " ")).unwrap_or_default();
        // SAFETY: the host's logger, called with a "%s" format and one C string.
        unsafe {
            logger(
                env,
                name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            )
        };
    };
    let result = catch_panic(AssertUnwindSafe(|| {
        if name.is_empty() {
            complain(
                fmi2Error,
                c"logStatusError",
                "fmi2Instantiate: instanceName must be a non-empty string",
            );
            return ptr::null_mut();
        }
        let co_simulation = match fmu_type {
            0 => false,
            1 => true,
            other => {
                complain(
                    fmi2Error,
                    c"logStatusError",
                    &format!("fmi2Instantiate: fmuType = {other} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"),
                );
                return ptr::null_mut();
            }
        };
        let expected = guid::<M>();
        let given = if fmu_guid.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(fmu_guid) }
                .to_string_lossy()
                .into_owned()
        };
        if given != expected {
            complain(
                fmi2Error,
                c"logStatusError",
                &format!(
                    "fmi2Instantiate: GUID \"{given}\" does not match this FMU ({} {expected}); \
                     the modelDescription.xml and the binary are from different builds",
                    M::INFO.name
                ),
            );
            return ptr::null_mut();
        }
        let inst = Box::new(Instance::<M>::new(
            name.to_owned(),
            co_simulation,
            callbacks.logger,
            env,
            logging_on != fmi2False,
        ));
        Box::into_raw(inst) as fmi2Component
    }));
    result.unwrap_or_else(|panic| {
        complain(
            fmi2Fatal,
            c"logStatusFatal",
            &format!("fmi2Instantiate: internal error (panic): {panic}"),
        );
        ptr::null_mut()
    })
}

/// `fmi2FreeInstance`: frees the instance and every FMU state it allocated that the host did
/// not free. A component of another FMU is left alone.
pub unsafe extern "C" fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: as in `guarded`: every exosim instance starts with a `Head`.
    let head = unsafe { &*(c as *const Head) };
    if head.tag != tag_of::<M>(INSTANCE_MAGIC) {
        if head.tag.magic == INSTANCE_MAGIC {
            head.log(
                fmi2Error,
                "logStatusError",
                "fmi2FreeInstance: the component is an instance of another FMU; not freed",
            );
        }
        return;
    }
    // Kept apart from the instance, to report a panic in its drop.
    let reporter = Head {
        tag: head.tag,
        name: head.name.clone(),
        logger: head.logger,
        environment: head.environment,
    };
    let freed = catch_panic(|| {
        // SAFETY: `c` came from `instantiate::<M>` and is freed once, as the standard requires.
        let mut inst = unsafe { Box::from_raw(c as *mut Instance<M>) };
        for s in inst.states.drain(..) {
            // SAFETY: the list holds exactly the states this instance allocated and not freed.
            let mut state = unsafe { Box::from_raw(s as *mut SavedState<M>) };
            state.tag.magic = 0;
        }
        inst.head.tag.magic = 0;
    });
    if let Err(panic) = freed {
        reporter.log(
            fmi2Fatal,
            "logStatusFatal",
            &format!("fmi2FreeInstance: internal error (panic): {panic}"),
        );
    }
}

/// `fmi2SetupExperiment`.
pub unsafe extern "C" fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetupExperiment", mask::INSTANTIATED, |inst| {
        inst.setup_experiment(
            (tolerance_defined != fmi2False).then_some(tolerance),
            start,
            (stop_defined != fmi2False).then_some(stop),
        )
    })
}

/// `fmi2EnterInitializationMode`.
pub unsafe extern "C" fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(
        c,
        "fmi2EnterInitializationMode",
        mask::INSTANTIATED,
        |inst| inst.enter_initialization(),
    )
}

/// `fmi2ExitInitializationMode`.
pub unsafe extern "C" fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2ExitInitializationMode", mask::INIT, |inst| {
        inst.exit_initialization()
    })
}

/// `fmi2Terminate`.
pub unsafe extern "C" fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2Terminate", mask::TERMINATE, |inst| inst.terminate())
}

/// `fmi2Reset`.
pub unsafe extern "C" fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2Reset", mask::ANY, |inst| {
        inst.reset();
        Ok(fmi2OK)
    })
}

/// `fmi2GetReal`.
pub unsafe extern "C" fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetReal", mask::GET, |inst| {
        let vr = arr(vr, n, "fmi2GetReal: vr")?;
        let values = arr_mut(values, n, "fmi2GetReal: value")?;
        inst.get_real(vr, values)
    })
}

/// `fmi2GetInteger`.
pub unsafe extern "C" fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *mut fmi2Integer,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetInteger", mask::GET, |inst| {
        let vr = arr(vr, n, "fmi2GetInteger: vr")?;
        let values = arr_mut(values, n, "fmi2GetInteger: value")?;
        inst.get_integer(vr, values)
    })
}

/// `fmi2GetBoolean`.
pub unsafe extern "C" fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetBoolean", mask::GET, |inst| {
        let vr = arr(vr, n, "fmi2GetBoolean: vr")?;
        let values = arr_mut(values, n, "fmi2GetBoolean: value")?;
        let mut b = vec![false; n];
        let status = inst.get_boolean(vr, &mut b)?;
        for (v, b) in values.iter_mut().zip(b) {
            *v = if b { fmi2True } else { fmi2False };
        }
        Ok(status)
    })
}

/// `fmi2GetString`: exosim models have no String variables, so any value reference is unknown.
pub unsafe extern "C" fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *mut fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetString", mask::GET, |_| {
        let vr = arr(vr, n, "fmi2GetString: vr")?;
        arr_mut(values, n, "fmi2GetString: value")?;
        match vr.first() {
            Some(v) => Err(format!(
                "fmi2GetString: value reference {v} is not a String variable (this FMU has none)"
            )),
            None => Ok(fmi2OK),
        }
    })
}

/// `fmi2SetReal`.
pub unsafe extern "C" fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetReal", mask::SET, |inst| {
        let vr = arr(vr, n, "fmi2SetReal: vr")?;
        let values = arr(values, n, "fmi2SetReal: value")?;
        inst.set_real(vr, values)
    })
}

/// `fmi2SetInteger`.
pub unsafe extern "C" fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const fmi2Integer,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetInteger", mask::SET, |inst| {
        let vr = arr(vr, n, "fmi2SetInteger: vr")?;
        let values = arr(values, n, "fmi2SetInteger: value")?;
        inst.set_integer(vr, values)
    })
}

/// `fmi2SetBoolean`.
pub unsafe extern "C" fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetBoolean", mask::SET, |inst| {
        let vr = arr(vr, n, "fmi2SetBoolean: vr")?;
        let values = arr(values, n, "fmi2SetBoolean: value")?;
        let b: Vec<bool> = values.iter().map(|&v| v != fmi2False).collect();
        inst.set_boolean(vr, &b)
    })
}

/// `fmi2SetString`: no String variables.
pub unsafe extern "C" fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetString", mask::SET, |_| {
        let vr = arr(vr, n, "fmi2SetString: vr")?;
        arr(values, n, "fmi2SetString: value")?;
        match vr.first() {
            Some(v) => Err(format!(
                "fmi2SetString: value reference {v} is not a String variable (this FMU has none)"
            )),
            None => Ok(fmi2OK),
        }
    })
}

/// Allocates a new FMU state owned by `inst`.
fn new_state<M: Model>(inst: &mut Instance<M>, snapshot: Snapshot<M>) -> fmi2FMUstate {
    let p = Box::into_raw(Box::new(SavedState {
        tag: tag_of::<M>(STATE_MAGIC),
        snapshot,
    })) as fmi2FMUstate;
    inst.states.push(p);
    p
}

/// The saved state behind `state`, checked: one that `inst` allocated, or else one whose tag
/// says it is a live state of this FMU (made by another instance of it).
unsafe fn saved<'a, M: Model>(
    inst: &Instance<M>,
    state: fmi2FMUstate,
    function: &str,
) -> Result<&'a mut SavedState<M>, String> {
    if state.is_null() {
        return Err(format!("{function}: FMUstate is a null pointer"));
    }
    if !inst.states.contains(&state) {
        // SAFETY: a non-null FMUstate was made by an exosim FMU (the standard allows no other);
        // every exosim state starts with a `Tag` (#[repr(C)]).
        let tag = unsafe { &*(state as *const Tag) };
        if tag.magic == STATE_MAGIC && tag.interface != tag_of::<M>(STATE_MAGIC).interface {
            return Err(format!(
                "{function}: FMUstate is a state of another FMU (GUID {}), not of {} {}",
                guid_text(tag.interface),
                M::INFO.name,
                guid::<M>()
            ));
        }
        if *tag != tag_of::<M>(STATE_MAGIC) {
            return Err(format!(
                "{function}: FMUstate is not a live state of this FMU (freed already?)"
            ));
        }
    }
    // SAFETY: checked above: a state of this FMU that has not been freed.
    Ok(unsafe { &mut *(state as *mut SavedState<M>) })
}

/// `fmi2GetFMUstate`: a copy of the instance data; overwrites `*state` when it is a state of
/// this FMU, else allocates a new one.
pub unsafe extern "C" fn get_fmu_state<M: Model>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetFMUstate", mask::ANY, |inst| {
        out_ptr(state, "fmi2GetFMUstate: FMUstate")?;
        if (*state).is_null() {
            *state = new_state(inst, inst.data.clone());
        } else {
            let s = saved::<M>(inst, *state, "fmi2GetFMUstate: *FMUstate is not null and")?;
            s.snapshot = inst.data.clone();
        }
        Ok(fmi2OK)
    })
}

/// `fmi2SetFMUstate`: restores the data, the call-sequence state and the status of the last
/// step saved in the state.
pub unsafe extern "C" fn set_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetFMUstate", mask::ANY, |inst| {
        let s = saved::<M>(inst, state, "fmi2SetFMUstate")?;
        inst.restore(&s.snapshot)
    })
}

/// `fmi2FreeFMUstate`: frees a state this instance allocated and sets `*state` to null.
pub unsafe extern "C" fn free_fmu_state<M: Model>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, "fmi2FreeFMUstate", mask::ANY, |inst| {
        if state.is_null() || (*state).is_null() {
            return Ok(fmi2OK);
        }
        let Some(i) = inst.states.iter().position(|&p| p == *state) else {
            saved::<M>(inst, *state, "fmi2FreeFMUstate")?;
            return Err(
                "fmi2FreeFMUstate: the state was allocated by another instance; free it there"
                    .into(),
            );
        };
        inst.states.swap_remove(i);
        // SAFETY: the state is in this instance's list, so it is live and made by it.
        let mut boxed = Box::from_raw(*state as *mut SavedState<M>);
        boxed.tag.magic = 0;
        drop(boxed);
        *state = ptr::null_mut();
        Ok(fmi2OK)
    })
}

/// The serialized form of a saved state (see [`SERIALIZED_VERSION`] for the format).
fn encode_state<M: Model>(s: &Snapshot<M>) -> Result<Vec<u8>, String> {
    let mut out = Vec::with_capacity(HEADER_LEN + 256);
    out.extend_from_slice(SERIALIZED_MAGIC);
    out.extend_from_slice(&SERIALIZED_VERSION.to_le_bytes());
    out.extend_from_slice(&interface_hash::<M>().to_le_bytes());
    postcard::to_io(s, &mut out).map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
    Ok(out)
}

/// Reads a serialized state of model `M`; the error says why the bytes are not one.
fn decode_state<M: Model>(bytes: &[u8]) -> Result<Snapshot<M>, String> {
    if bytes.len() < HEADER_LEN || &bytes[..8] != SERIALIZED_MAGIC {
        return Err(format!(
            "{} bytes that are not a serialized exosim FMU state (no \"exosimSS\" header)",
            bytes.len()
        ));
    }
    let version = u16::from_le_bytes([bytes[8], bytes[9]]);
    if version != SERIALIZED_VERSION {
        return Err(format!(
            "the state has serialized-state format version {version}, this FMU reads version \
             {SERIALIZED_VERSION}"
        ));
    }
    let mut hash = [0u8; 16];
    hash.copy_from_slice(&bytes[10..HEADER_LEN]);
    let hash = u128::from_le_bytes(hash);
    if hash != interface_hash::<M>() {
        return Err(format!(
            "the state was saved by the FMU with GUID {}, not by this one ({} {})",
            guid_text(hash),
            M::INFO.name,
            guid::<M>()
        ));
    }
    let (snapshot, rest) = postcard::take_from_bytes::<Snapshot<M>>(&bytes[HEADER_LEN..])
        .map_err(|e| format!("the serialized state is damaged: {e}"))?;
    if !rest.is_empty() {
        return Err(format!(
            "the serialized state has {} bytes too many",
            rest.len()
        ));
    }
    let inputs = crate::model::real_inputs::<M>().len();
    if snapshot.input_derivatives.len() != inputs || snapshot.input_rates.len() != inputs {
        return Err(format!(
            "the serialized state is damaged: it has input derivatives for {} inputs, the model \
             has {inputs}",
            snapshot.input_derivatives.len()
        ));
    }
    Ok(snapshot)
}

/// The model inside a serialized state of model `M` (for tests and tools that inspect states).
pub fn model_of_serialized_state<M: Model>(bytes: &[u8]) -> Result<M, String> {
    decode_state::<M>(bytes).map(|s| s.model)
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe extern "C" fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SerializedFMUstateSize", mask::ANY, |inst| {
        out_ptr(size, "fmi2SerializedFMUstateSize: size")?;
        let s = saved::<M>(inst, state, "fmi2SerializedFMUstateSize")?;
        *size = encode_state(&s.snapshot)?.len();
        Ok(fmi2OK)
    })
}

/// `fmi2SerializeFMUstate`.
pub unsafe extern "C" fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SerializeFMUstate", mask::ANY, |inst| {
        let s = saved::<M>(inst, state, "fmi2SerializeFMUstate")?;
        let data = encode_state(&s.snapshot)?;
        if data.len() > size {
            return Err(format!(
                "fmi2SerializeFMUstate: size = {size} but the state needs {} bytes (ask fmi2SerializedFMUstateSize)",
                data.len()
            ));
        }
        let out = arr_mut(bytes, data.len(), "fmi2SerializeFMUstate: serializedState")?;
        for (o, b) in out.iter_mut().zip(&data) {
            *o = *b as fmi2Byte;
        }
        Ok(fmi2OK)
    })
}

/// `fmi2DeSerializeFMUstate`: always allocates a new state (`*state` is an output and is never
/// read).
pub unsafe extern "C" fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, "fmi2DeSerializeFMUstate", mask::ANY, |inst| {
        out_ptr(state, "fmi2DeSerializeFMUstate: FMUstate")?;
        let data = arr(
            bytes as *const u8,
            size,
            "fmi2DeSerializeFMUstate: serializedState",
        )?;
        let snapshot =
            decode_state::<M>(data).map_err(|e| format!("fmi2DeSerializeFMUstate: {e}"))?;
        *state = new_state(inst, snapshot);
        Ok(fmi2OK)
    })
}

/// `fmi2GetDirectionalDerivative`.
pub unsafe extern "C" fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetDirectionalDerivative", mask::GET, |inst| {
        let unknown = arr(
            unknown,
            n_unknown,
            "fmi2GetDirectionalDerivative: vUnknown_ref",
        )?;
        let known = arr(known, n_known, "fmi2GetDirectionalDerivative: vKnown_ref")?;
        let dv_known = arr(dv_known, n_known, "fmi2GetDirectionalDerivative: dvKnown")?;
        let dv_unknown = arr_mut(
            dv_unknown,
            n_unknown,
            "fmi2GetDirectionalDerivative: dvUnknown",
        )?;
        inst.directional_derivative(unknown, known, dv_known, dv_unknown)
    })
}

// ---- Model Exchange ----

/// `fmi2EnterEventMode`.
pub unsafe extern "C" fn enter_event_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2EnterEventMode", mask::EVENT_OR_CT, |inst| {
        inst.check_kind("fmi2EnterEventMode", false)?;
        inst.data.mode = Mode::EventMode;
        Ok(fmi2OK)
    })
}

/// `fmi2NewDiscreteStates`: exosim models have no discrete states or time events.
pub unsafe extern "C" fn new_discrete_states<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    guarded::<M>(c, "fmi2NewDiscreteStates", mask::EVENT, |inst| {
        inst.check_kind("fmi2NewDiscreteStates", false)?;
        out_ptr(info, "fmi2NewDiscreteStates: eventInfo")?;
        *info = fmi2EventInfo::default();
        Ok(fmi2OK)
    })
}

/// `fmi2EnterContinuousTimeMode`.
pub unsafe extern "C" fn enter_continuous_time_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2EnterContinuousTimeMode", mask::EVENT, |inst| {
        inst.check_kind("fmi2EnterContinuousTimeMode", false)?;
        inst.data.mode = Mode::ContinuousTimeMode;
        Ok(fmi2OK)
    })
}

/// `fmi2CompletedIntegratorStep`.
pub unsafe extern "C" fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2CompletedIntegratorStep", mask::CT, |inst| {
        inst.check_kind("fmi2CompletedIntegratorStep", false)?;
        out_ptr(
            enter_event_mode,
            "fmi2CompletedIntegratorStep: enterEventMode",
        )?;
        out_ptr(
            terminate_simulation,
            "fmi2CompletedIntegratorStep: terminateSimulation",
        )?;
        *enter_event_mode = fmi2False;
        *terminate_simulation = fmi2False;
        Ok(fmi2OK)
    })
}

/// `fmi2SetTime`.
pub unsafe extern "C" fn set_time<M: Model>(c: fmi2Component, t: fmi2Real) -> fmi2Status {
    guarded::<M>(c, "fmi2SetTime", mask::EVENT_OR_CT, |inst| {
        inst.check_kind("fmi2SetTime", false)?;
        inst.set_time(t)
    })
}

/// `fmi2SetContinuousStates`.
pub unsafe extern "C" fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    n: usize,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetContinuousStates", mask::CT, |inst| {
        inst.check_kind("fmi2SetContinuousStates", false)?;
        let x = arr(x, n, "fmi2SetContinuousStates: x")?;
        inst.set_states(x)
    })
}

/// `fmi2GetDerivatives`.
pub unsafe extern "C" fn get_derivatives<M: Model>(
    c: fmi2Component,
    dx: *mut fmi2Real,
    n: usize,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetDerivatives", mask::ME_GET, |inst| {
        inst.check_kind("fmi2GetDerivatives", false)?;
        let dx = arr_mut(dx, n, "fmi2GetDerivatives: derivatives")?;
        inst.get_derivatives(dx)
    })
}

/// `fmi2GetEventIndicators`: exosim models have none.
pub unsafe extern "C" fn get_event_indicators<M: Model>(
    c: fmi2Component,
    _z: *mut fmi2Real,
    n: usize,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetEventIndicators", mask::ME_GET, |inst| {
        inst.check_kind("fmi2GetEventIndicators", false)?;
        if n != 0 {
            return Err(format!(
                "fmi2GetEventIndicators: ni = {n}, but the model has 0 event indicators"
            ));
        }
        Ok(fmi2OK)
    })
}

/// `fmi2GetContinuousStates`.
pub unsafe extern "C" fn get_continuous_states<M: Model>(
    c: fmi2Component,
    x: *mut fmi2Real,
    n: usize,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetContinuousStates", mask::ME_GET, |inst| {
        inst.check_kind("fmi2GetContinuousStates", false)?;
        let x = arr_mut(x, n, "fmi2GetContinuousStates: x")?;
        inst.get_states(x)
    })
}

/// `fmi2GetNominalsOfContinuousStates`.
pub unsafe extern "C" fn get_nominals_of_continuous_states<M: Model>(
    c: fmi2Component,
    x: *mut fmi2Real,
    n: usize,
) -> fmi2Status {
    guarded::<M>(
        c,
        "fmi2GetNominalsOfContinuousStates",
        mask::NOMINALS,
        |inst| {
            inst.check_kind("fmi2GetNominalsOfContinuousStates", false)?;
            let x = arr_mut(x, n, "fmi2GetNominalsOfContinuousStates: x_nominal")?;
            inst.get_nominals(x)
        },
    )
}

// ---- Co-Simulation ----

/// `fmi2SetRealInputDerivatives` (orders 1 to 3, continuous Real inputs; see
/// `Instance::set_real_input_derivatives`).
pub unsafe extern "C" fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    values: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    guarded::<M>(c, F, mask::SET, |inst| {
        inst.check_kind(F, true)?;
        let vr = unsafe { arr(vr, n, "fmi2SetRealInputDerivatives: vr") }?;
        let order = unsafe { arr(order, n, "fmi2SetRealInputDerivatives: order") }?;
        let values = unsafe { arr(values, n, "fmi2SetRealInputDerivatives: value") }?;
        inst.set_real_input_derivatives(vr, order, values)
    })
}

/// `fmi2GetRealOutputDerivatives` (order 1, Real outputs; see
/// `Instance::get_real_output_derivatives`).
pub unsafe extern "C" fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    values: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    guarded::<M>(c, F, mask::GET, |inst| {
        inst.check_kind(F, true)?;
        let vr = unsafe { arr(vr, n, "fmi2GetRealOutputDerivatives: vr") }?;
        let order = unsafe { arr(order, n, "fmi2GetRealOutputDerivatives: order") }?;
        let values = unsafe { arr_mut(values, n, "fmi2GetRealOutputDerivatives: value") }?;
        inst.get_real_output_derivatives(vr, order, values)
    })
}

/// `fmi2DoStep`.
pub unsafe extern "C" fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2DoStep", mask::DO_STEP, |inst| {
        inst.check_kind("fmi2DoStep", true)?;
        inst.do_step(current_communication_point, communication_step_size)
    })
}

/// `fmi2CancelStep`: steps are synchronous, so there is never one to cancel.
pub unsafe extern "C" fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2CancelStep", mask::ANY, |inst| {
        inst.check_kind("fmi2CancelStep", true)?;
        Err(
            "fmi2CancelStep: Illegal call sequence (steps are synchronous; none is in progress)"
                .into(),
        )
    })
}

fn status_kind(function: &str, kind: c_int) -> Result<fmi2StatusKind, String> {
    Ok(match kind {
        0 => fmi2StatusKind::fmi2DoStepStatus,
        1 => fmi2StatusKind::fmi2PendingStatus,
        2 => fmi2StatusKind::fmi2LastSuccessfulTime,
        3 => fmi2StatusKind::fmi2Terminated,
        other => return Err(format!("{function}: {other} is not an fmi2StatusKind")),
    })
}

/// `fmi2GetStatus` (fmi2DoStepStatus: status of the last step).
pub unsafe extern "C" fn get_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Status,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetStatus", mask::STATUS, |inst| {
        inst.check_kind("fmi2GetStatus", true)?;
        out_ptr(value, "fmi2GetStatus: value")?;
        match status_kind("fmi2GetStatus", kind)? {
            fmi2StatusKind::fmi2DoStepStatus => {
                *value = if inst.data.last_step_discarded {
                    fmi2Discard
                } else {
                    fmi2OK
                };
                Ok(fmi2OK)
            }
            k => Err(format!("fmi2GetStatus: {k:?} has no fmi2Status value")),
        }
    })
}

/// `fmi2GetRealStatus` (fmi2LastSuccessfulTime).
pub unsafe extern "C" fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetRealStatus", mask::STATUS, |inst| {
        inst.check_kind("fmi2GetRealStatus", true)?;
        out_ptr(value, "fmi2GetRealStatus: value")?;
        match status_kind("fmi2GetRealStatus", kind)? {
            fmi2StatusKind::fmi2LastSuccessfulTime => {
                *value = inst.data.last_successful_time;
                Ok(fmi2OK)
            }
            k => Err(format!("fmi2GetRealStatus: {k:?} has no Real value")),
        }
    })
}

/// `fmi2GetIntegerStatus`: no Integer status is defined by FMI 2.0.
pub unsafe extern "C" fn get_integer_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetIntegerStatus", mask::STATUS, |inst| {
        inst.check_kind("fmi2GetIntegerStatus", true)?;
        out_ptr(value, "fmi2GetIntegerStatus: value")?;
        let k = status_kind("fmi2GetIntegerStatus", kind)?;
        Err(format!("fmi2GetIntegerStatus: {k:?} has no Integer value"))
    })
}

/// `fmi2GetBooleanStatus` (fmi2Terminated: exosim FMUs never ask to stop).
pub unsafe extern "C" fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetBooleanStatus", mask::STATUS, |inst| {
        inst.check_kind("fmi2GetBooleanStatus", true)?;
        out_ptr(value, "fmi2GetBooleanStatus: value")?;
        match status_kind("fmi2GetBooleanStatus", kind)? {
            fmi2StatusKind::fmi2Terminated => {
                *value = fmi2False;
                Ok(fmi2OK)
            }
            k => Err(format!("fmi2GetBooleanStatus: {k:?} has no Boolean value")),
        }
    })
}

/// `fmi2GetStringStatus` (fmi2PendingStatus: never pending).
pub unsafe extern "C" fn get_string_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetStringStatus", mask::STATUS, |inst| {
        inst.check_kind("fmi2GetStringStatus", true)?;
        out_ptr(value, "fmi2GetStringStatus: value")?;
        match status_kind("fmi2GetStringStatus", kind)? {
            fmi2StatusKind::fmi2PendingStatus => {
                *value = c"".as_ptr();
                Ok(fmi2OK)
            }
            k => Err(format!("fmi2GetStringStatus: {k:?} has no String value")),
        }
    })
}
