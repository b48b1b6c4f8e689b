//! What a model provides: equations only. The layer does everything else.

use crate::description::ModelInfo;
use crate::logger::Logger;
use crate::snapshot::{Reader, Writer};
use crate::variables::{Store, Variable, Vr};

/// How a step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Step {
    /// Reached t + h.
    Done,
    /// Could not go on (fmi2Discard): the store holds the last good values,
    /// reached at `reached`; `reason` is logged.
    Discard { reached: f64, reason: String },
}

/// A model: its table, its start state, initialization and one step.
///
/// The model reads inputs and parameters from the [`Store`] and writes its
/// outputs there; anything else it keeps (random generator state, sample
/// counters) lives in `Self`, which must round-trip through `save`/`restore`
/// for FMU state serialization.
pub trait Model: Clone + Send + 'static {
    const INFO: ModelInfo;
    const VARIABLES: &'static [Variable];
    /// The layout of what `save` writes: change it whenever `save` does, so
    /// a serialized FMU state of another layout is refused, not misread.
    const STATE_VERSION: u32;

    /// The model as instantiated, with the store at its start values.
    fn new(store: &Store) -> Self;

    /// Check parameters and compute the initial outputs and calculated
    /// parameters. Called whenever a value is read during initialization
    /// and on leaving it, so it must be a pure function of the store.
    /// The layer has already checked every input and parameter against its
    /// table entry (finite, `min`/`max`, [`crate::Rule`]): check here only
    /// what relates several. An `Err` names the parameters at fault.
    fn initialize(&mut self, store: &mut Store, log: &Logger) -> Result<(), String>;

    /// Advance from `t` to `t + h`. An `Err` is fmi2Error. After a step the
    /// layer checks every Real output: one that is not finite ends the step
    /// with fmi2Discard, the outputs back at their values before it.
    fn do_step(&mut self, store: &mut Store, t: f64, h: f64, log: &Logger) -> Result<Step, String>;

    /// Recompute what depends directly on inputs (direct-feedthrough outputs,
    /// state derivatives) after inputs were set between steps. Called before
    /// such values are read; it must not advance time or draw random numbers.
    fn refresh(&mut self, _store: &mut Store) {}

    /// Must `refresh` run before `vrs` are read? `inputs_changed`: inputs or tunable parameters
    /// were set since the last step or refresh. By default a read after such a set refreshes
    /// when one of `vrs` may depend directly on an input ([`Variable::may_feed_through`]: an
    /// output whose `dependencies` are not empty, a local, a calculated parameter); a read of
    /// inputs, parameters and outputs declared to depend on no input finds them as they are.
    /// A model whose `refresh` recomputes such an output from a tunable parameter answers
    /// `inputs_changed` here. A model may also leave an output that costs an evaluation of its
    /// equations (AuvPlant's state derivatives) out of `do_step`, for `refresh` to compute
    /// only when a read asks for it, and a model whose `refresh` computes only such outputs
    /// may answer `false` for every other read (a master's connected outputs), which then
    /// costs no evaluation.
    fn needs_refresh(&self, vrs: &[Vr], inputs_changed: bool) -> bool {
        inputs_changed
            && vrs.iter().any(|&vr| {
                Self::VARIABLES
                    .get(vr as usize)
                    .is_none_or(Variable::may_feed_through)
            })
    }

    /// Model Exchange: the importer has set the continuous states in the store. Recompute
    /// what is computed from them (outputs) and leave the state derivatives to `refresh`
    /// (say so through `needs_refresh`). It must not draw random numbers or advance time.
    fn states_set(&mut self, _store: &mut Store) {}

    /// Model Exchange, in Event Mode at time `t`: handle the model's time events due at `t`
    /// (discrete changes it makes on a clock of its own) and return when the next one is
    /// (`None`: no more).
    fn time_event(&mut self, _store: &mut Store, _t: f64) -> Option<f64> {
        None
    }

    /// Model Exchange, in Event Mode at time `t`, before `time_event`: why the time events
    /// due at `t` are more than one call may handle in bounded time (an importer set the time
    /// far past the next one). An `Err` is fmi2Error, and `time_event` is not called.
    fn check_time_events(&self, _store: &Store, _t: f64) -> Result<(), String> {
        Ok(())
    }

    /// J·v: derivatives of `unknowns` (outputs, state derivatives) along the
    /// direction `seed` in `knowns` (inputs, states), written to `out`.
    fn directional_derivative(
        &self,
        _store: &Store,
        _unknowns: &[Vr],
        _knowns: &[Vr],
        _seed: &[f64],
        _out: &mut [f64],
    ) -> Result<(), String> {
        Err("this FMU does not provide directional derivatives".into())
    }

    /// Write the internal state that is not in the store.
    fn save(&self, _out: &mut Writer) {}

    /// Read what `save` wrote, into a model made by `new` from `store`, which holds the values
    /// of the state being restored (so what the model derives from its parameters, a design,
    /// can be derived again rather than saved).
    fn restore(&mut self, _store: &Store, _input: &mut Reader) -> Result<(), String> {
        Ok(())
    }
}
