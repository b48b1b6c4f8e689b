//! A generic FMI 3.0 export layer, beside the FMI 2.0 one ([`fmi2`]).
//!
//! Split as in the Modelica Reference-FMUs, whose 2.0 and 3.0 sets are built from one model
//! source: a model is written once, as an [`fmi2::Model`] with its variable table, and this
//! crate gives it the FMI 3.0 entry points. What both versions share lives in `fmi2` and is
//! used from there (the state machine and its checks, the store and value references, FMU
//! state bytes, logging, the component handle and the panic guard); this crate holds what
//! FMI 3.0 does differently:
//!
//! - [`access`]: which `fmi3Get*`/`fmi3Set*` family moves each variable, and `time`;
//! - [`abi`]: the entry points' FMI 3.0 shapes (`nValues`, one-byte Booleans, `fmi3DoStep`'s
//!   out-arguments, Model Exchange's `fmi3UpdateDiscreteStates`);
//! - [`description`]: the FMI 3.0 `modelDescription.xml` and the instantiation token, from the
//!   same table;
//! - [`export_fmu!`]: every function of `fmi3Functions.h`, unprefixed.
//!
//! The `fmi2*` and `fmi3*` names do not collide, so a model's `cdylib` exports both sets
//! (`fmi2::export_fmu!` and `fmi3::export_fmu!`) and the same binary serves its FMI 2.0 and
//! FMI 3.0 archives. There is no global state: every instance owns all of its data.

pub mod abi;
pub mod access;
pub mod description;
pub mod types;

/// Export every function of `fmi3Functions.h` for `$model`, unprefixed. Put exactly one in a
/// model's `cdylib` crate, beside its `fmi2::export_fmu!`.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        /// The model type the exported FMI 3.0 functions run.
        type Fmi3ExportedModel = $model;
        pub mod fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use std::ffi::c_char;
            use $crate::abi;
            use $crate::access::Access;
            use $crate::types::*;
            type M = super::Fmi3ExportedModel;

            use $crate::__fmi2_abi::{integer_out, real_out};
            fn boolean_out(v: &$crate::__Value) -> Boolean {
                $crate::__fmi2_abi::boolean_out(v) as Boolean
            }
            fn none<T>(_: &$crate::__Value) -> T {
                unreachable!("the layer has no variable of this type")
            }
            fn refused<T>(_: &T) -> $crate::__Result {
                unreachable!("the layer has no variable of this type")
            }
            fn no_time<T>(_: f64) -> T {
                unreachable!("time is a Float64")
            }

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                abi::version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: Instance3,
                on: Boolean,
                n: usize,
                categories: *const FmiString,
            ) -> Status {
                unsafe { $crate::__fmi2_abi::set_debug_logging::<M>(c, on != 0, n, categories) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: FmiString,
                token: FmiString,
                _resource_path: FmiString,
                _visible: Boolean,
                logging_on: Boolean,
                environment: InstanceEnvironment,
                log_message: Option<LogMessage>,
            ) -> Instance3 {
                unsafe { abi::instantiate::<M>(name, token, logging_on, environment, log_message, None) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: FmiString,
                token: FmiString,
                _resource_path: FmiString,
                _visible: Boolean,
                logging_on: Boolean,
                event_mode_used: Boolean,
                _early_return_allowed: Boolean,
                _required_intermediate_variables: *const ValueReference,
                n_required_intermediate_variables: usize,
                environment: InstanceEnvironment,
                log_message: Option<LogMessage>,
                _intermediate_update: IntermediateUpdate,
            ) -> Instance3 {
                let options = abi::CoSimulationOptions {
                    event_mode_used: event_mode_used != 0,
                    n_required_intermediate_variables,
                };
                unsafe {
                    abi::instantiate::<M>(name, token, logging_on, environment, log_message, Some(options))
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: FmiString,
                _token: FmiString,
                _resource_path: FmiString,
                _visible: Boolean,
                _logging_on: Boolean,
                environment: InstanceEnvironment,
                log_message: Option<LogMessage>,
                _clock_update: ClockUpdate,
                _lock: Preemption,
                _unlock: Preemption,
            ) -> Instance3 {
                unsafe { abi::instantiate_scheduled_execution::<M>(name, environment, log_message) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: Instance3) {
                unsafe { $crate::__fmi2_abi::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: Instance3,
                _tolerance_defined: Boolean,
                _tolerance: Float64,
                start: Float64,
                stop_defined: Boolean,
                stop: Float64,
            ) -> Status {
                let stop = (stop_defined != 0).then_some(stop);
                unsafe { abi::enter_initialization_mode::<M>(c, start, stop) }
            }
            $crate::__instance_calls! { Instance3:
                fmi3ExitInitializationMode = $crate::__fmi2_abi::exit_initialization_mode;
                fmi3EnterEventMode = $crate::__fmi2_abi::enter_event_mode;
                fmi3Terminate = $crate::__fmi2_abi::terminate;
                fmi3Reset = $crate::__fmi2_abi::reset;
                fmi3EnterContinuousTimeMode = $crate::__fmi2_abi::enter_continuous_time_mode;
                fmi3EnterStepMode = abi::enter_step_mode;
            }

            $crate::__fmi3_numbers! {
                fmi3GetFloat32 fmi3SetFloat32 Float32 = Float32: none, refused, no_time;
                fmi3GetFloat64 fmi3SetFloat64 Float64 = Float64: real_out, |x: &f64| Ok($crate::__Value::Real(*x)), |t| t;
                fmi3GetInt8 fmi3SetInt8 i8 = Int8: none, refused, no_time;
                fmi3GetUInt8 fmi3SetUInt8 u8 = UInt8: none, refused, no_time;
                fmi3GetInt16 fmi3SetInt16 i16 = Int16: none, refused, no_time;
                fmi3GetUInt16 fmi3SetUInt16 u16 = UInt16: none, refused, no_time;
                fmi3GetInt32 fmi3SetInt32 i32 = Int32: integer_out, |x: &i32| Ok($crate::__Value::Integer(*x)), no_time;
                fmi3GetUInt32 fmi3SetUInt32 u32 = UInt32: none, refused, no_time;
                fmi3GetInt64 fmi3SetInt64 i64 = Int64: |v| integer_out(v) as i64, |x: &i64| abi::enumeration_value("fmi3SetInt64", *x), no_time;
                fmi3GetUInt64 fmi3SetUInt64 u64 = UInt64: none, refused, no_time;
                fmi3GetBoolean fmi3SetBoolean Boolean = Boolean: boolean_out, |x: &Boolean| Ok($crate::__Value::Boolean(*x != 0)), no_time;
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                c: Instance3,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut FmiString,
                n_values: usize,
            ) -> Status {
                unsafe { abi::get_string::<M>(c, (vr, nvr), (values, n_values)) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                c: Instance3,
                vr: *const ValueReference,
                nvr: usize,
                values: *const FmiString,
                n_values: usize,
            ) -> Status {
                unsafe { abi::set_string::<M>(c, (vr, nvr), (values, n_values)) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: Instance3,
                vr: *const ValueReference,
                nvr: usize,
                _value_sizes: *mut usize,
                values: *mut Binary,
                n_values: usize,
            ) -> Status {
                unsafe {
                    abi::get::<M, Binary>(c, "fmi3GetBinary", Access::Binary, (vr, nvr), (values, n_values), none, no_time)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: Instance3,
                vr: *const ValueReference,
                nvr: usize,
                _value_sizes: *const usize,
                values: *const Binary,
                n_values: usize,
            ) -> Status {
                unsafe {
                    abi::set::<M, Binary>(c, "fmi3SetBinary", Access::Binary, (vr, nvr), (values, n_values), refused)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(c: Instance3, s: *mut FmuState) -> Status {
                unsafe { $crate::__fmi2_abi::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: Instance3, s: FmuState) -> Status {
                unsafe { $crate::__fmi2_abi::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(c: Instance3, s: *mut FmuState) -> Status {
                unsafe { $crate::__fmi2_abi::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: Instance3,
                s: FmuState,
                size: *mut usize,
            ) -> Status {
                unsafe { $crate::__fmi2_abi::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: Instance3,
                s: FmuState,
                bytes: *mut Byte,
                size: usize,
            ) -> Status {
                unsafe { $crate::__fmi2_abi::serialize_fmu_state::<M>(c, s, bytes.cast(), size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: Instance3,
                bytes: *const Byte,
                size: usize,
                s: *mut FmuState,
            ) -> Status {
                unsafe { $crate::__fmi2_abi::deserialize_fmu_state::<M>(c, bytes.cast(), size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: Instance3,
                unknowns: *const ValueReference,
                n_unknowns: usize,
                knowns: *const ValueReference,
                n_knowns: usize,
                seed: *const Float64,
                n_seed: usize,
                sensitivity: *mut Float64,
                n_sensitivity: usize,
            ) -> Status {
                unsafe {
                    abi::get_directional_derivative::<M>(
                        c,
                        (unknowns, n_unknowns),
                        (knowns, n_knowns),
                        (seed, n_seed),
                        (sensitivity, n_sensitivity),
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: Instance3,
                discrete_states_need_update: *mut Boolean,
                terminate_simulation: *mut Boolean,
                nominals_changed: *mut Boolean,
                values_changed: *mut Boolean,
                next_event_time_defined: *mut Boolean,
                next_event_time: *mut Float64,
            ) -> Status {
                let flags = [
                    discrete_states_need_update,
                    terminate_simulation,
                    nominals_changed,
                    values_changed,
                    next_event_time_defined,
                ];
                unsafe { abi::update_discrete_states::<M>(c, flags, next_event_time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: Instance3,
                _no_prior: Boolean,
                enter_event_mode: *mut Boolean,
                terminate_simulation: *mut Boolean,
            ) -> Status {
                unsafe {
                    $crate::__fmi2_abi::completed_integrator_step::<M, Boolean>(c, enter_event_mode, terminate_simulation)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(c: Instance3, t: Float64) -> Status {
                unsafe { $crate::__fmi2_abi::set_time::<M>(c, t) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                c: Instance3,
                x: *const Float64,
                nx: usize,
            ) -> Status {
                unsafe { $crate::__fmi2_abi::set_continuous_states::<M>(c, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                c: Instance3,
                dx: *mut Float64,
                nx: usize,
            ) -> Status {
                unsafe { $crate::__fmi2_abi::get_continuous::<M>(c, true, dx, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                c: Instance3,
                _z: *mut Float64,
                nz: usize,
            ) -> Status {
                unsafe { $crate::__fmi2_abi::get_event_indicators::<M>(c, nz) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                c: Instance3,
                x: *mut Float64,
                nx: usize,
            ) -> Status {
                unsafe { $crate::__fmi2_abi::get_continuous::<M>(c, false, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: Instance3,
                x: *mut Float64,
                nx: usize,
            ) -> Status {
                unsafe { $crate::__fmi2_abi::get_nominals::<M>(c, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                c: Instance3,
                n: *mut usize,
            ) -> Status {
                unsafe { abi::get_number::<M>(c, false, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                c: Instance3,
                n: *mut usize,
            ) -> Status {
                unsafe { abi::get_number::<M>(c, true, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: Instance3,
                t: Float64,
                h: Float64,
                _no_prior: Boolean,
                event_handling_needed: *mut Boolean,
                terminate_simulation: *mut Boolean,
                early_return: *mut Boolean,
                last_successful_time: *mut Float64,
            ) -> Status {
                unsafe {
                    abi::do_step::<M>(
                        c,
                        t,
                        h,
                        event_handling_needed,
                        terminate_simulation,
                        early_return,
                        last_successful_time,
                    )
                }
            }

            $crate::__fmi3_unavailable! {
                "this FMU has no clocks" => {
                    fmi3GetClock(*const ValueReference, usize, *mut Clock);
                    fmi3SetClock(*const ValueReference, usize, *const Clock);
                    fmi3GetIntervalDecimal(*const ValueReference, usize, *mut Float64, *mut IntervalQualifier);
                    fmi3GetIntervalFraction(*const ValueReference, usize, *mut u64, *mut u64, *mut IntervalQualifier);
                    fmi3GetShiftDecimal(*const ValueReference, usize, *mut Float64);
                    fmi3GetShiftFraction(*const ValueReference, usize, *mut u64, *mut u64);
                    fmi3SetIntervalDecimal(*const ValueReference, usize, *const Float64);
                    fmi3SetIntervalFraction(*const ValueReference, usize, *const u64, *const u64);
                    fmi3SetShiftDecimal(*const ValueReference, usize, *const Float64);
                    fmi3SetShiftFraction(*const ValueReference, usize, *const u64, *const u64);
                }
                "providesPerElementDependencies is false: the dependencies are those of ModelStructure" => {
                    fmi3GetNumberOfVariableDependencies(ValueReference, *mut usize);
                    fmi3GetVariableDependencies(
                        ValueReference, *mut usize, *mut ValueReference, *mut usize, *mut DependencyKind, usize
                    );
                }
                "providesAdjointDerivatives is false: use fmi3GetDirectionalDerivative" => {
                    fmi3GetAdjointDerivative(
                        *const ValueReference, usize, *const ValueReference, usize, *const Float64, usize, *mut Float64, usize
                    );
                }
                "this FMU has no structural parameters (no Configuration Mode)" => {
                    fmi3EnterConfigurationMode();
                    fmi3ExitConfigurationMode();
                }
                "providesEvaluateDiscreteStates is false: this FMU has no clocked partitions" => {
                    fmi3EvaluateDiscreteStates();
                }
                "maxOutputDerivativeOrder is 0: no output derivatives" => {
                    fmi3GetOutputDerivatives(*const ValueReference, usize, *const i32, *mut Float64, usize);
                }
                "this FMU has no Scheduled Execution interface" => {
                    fmi3ActivateModelPartition(ValueReference, Float64);
                }
            }
        }
    };
}

/// The get/set pair of each number and Boolean family, for [`export_fmu!`] (which has `M`,
/// `abi` and the C types in scope): `$get`/`$set` for the C type `$t`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_numbers {
    ($($get:ident $set:ident $t:ty = $access:ident: $to:expr, $from:expr, $time:expr;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: Instance3,
            vr: *const ValueReference,
            nvr: usize,
            values: *mut $t,
            n_values: usize,
        ) -> Status {
            unsafe {
                abi::get::<M, $t>(c, stringify!($get), Access::$access, (vr, nvr), (values, n_values), $to, $time)
            }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: Instance3,
            vr: *const ValueReference,
            nvr: usize,
            values: *const $t,
            n_values: usize,
        ) -> Status {
            unsafe {
                abi::set::<M, $t>(c, stringify!($set), Access::$access, (vr, nvr), (values, n_values), $from)
            }
        }
    )*};
}

/// Entry points that answer fmi3Error with a log line saying `$why` (this FMU has no such
/// capability), for [`export_fmu!`]: each with the C types of its arguments after the
/// instance, none of which it reads.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_unavailable {
    ($($why:literal => { $($name:ident($($ty:ty),*);)* })*) => {$($(
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: Instance3 $(, _: $ty)*) -> Status {
            unsafe { abi::not_available::<M>(c, stringify!($name), $why) }
        }
    )*)*};
}

#[doc(hidden)]
pub use fmi2::__instance_calls;
#[doc(hidden)]
pub use fmi2::abi as __fmi2_abi;
#[doc(hidden)]
pub use fmi2::variables::Value as __Value;
#[doc(hidden)]
pub type __Result = fmi2::instance::Result<fmi2::variables::Value>;
