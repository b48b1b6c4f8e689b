//! The shell of an observer-based sampled controller FMU (LqgAutopilot, HeadingAutopilot):
//! what such a model keeps besides its equations, written once. A controller of this kind
//! derives a design (gains, discrete matrices) from its parameters, carries an estimate and a
//! command from sample to sample, and runs on the clock of [`crate::sampling`]. Its crate
//! writes only the [`Law`]: the observer update, the control law and what it publishes. The
//! [`Controller`] holds the design (computed again only when a parameter changed, and again
//! from the parameters when an FMU state is restored) and the state, and is the [`Model`]:
//! the FMU crate names `Controller<ItsLaw, N>` and exports it.

use crate::cache::ByParameters;
use crate::description::ModelInfo;
use crate::logger::Logger;
use crate::model::{Model, Step};
use crate::sampling::{SampleClock, Sampled};
use crate::snapshot::{Reader, Writer};
use crate::variables::{Store, Variable, Vr};

/// What an observer-based sampled controller carries from step to step besides
/// its design: the estimate `x̂`, the command `u` applied since the last sample
/// instant, and the clock. One FMU-state layout (`x̂`, `u`, clock) for every such
/// controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObserverState<const N: usize> {
    pub x: [f64; N],
    pub u: f64,
    pub clock: SampleClock,
}

impl<const N: usize> ObserverState<N> {
    /// At initialization: the estimate `x`, no command yet, the clock before
    /// the first communication point.
    pub fn start(x: [f64; N]) -> Self {
        ObserverState {
            x,
            u: 0.0,
            clock: SampleClock::default(),
        }
    }

    pub fn save(&self, out: &mut Writer) {
        out.f64s(&self.x);
        out.f64(self.u);
        self.clock.save(out);
    }

    /// What [`ObserverState::save`] wrote; an error (a truncated or non-finite
    /// state) names what is wrong.
    pub fn restore(input: &mut Reader) -> Result<Self, String> {
        let mut x = [0.0; N];
        input.f64s(&mut x)?;
        let u = input.f64()?;
        let clock = SampleClock::restore(input)?;
        Ok(ObserverState { x, u, clock })
    }
}

/// The equations of an observer-based controller, on its design `Design` and its state.
pub trait Law<const N: usize>: 'static {
    /// The FMU's identity and its variables: those of the [`Model`] `Controller<Self, N>`.
    const INFO: ModelInfo;
    const VARIABLES: &'static [Variable];
    /// The parameter that holds the sample time.
    const SAMPLE_TIME: Vr;
    type Design: Send + Sync + 'static;
    /// The design for the parameters in `store`; an error names the parameter at fault.
    fn design(store: &Store) -> Result<Self::Design, String>;
    /// At the end of initialization, with the design in use (`computed`: computed by this
    /// call, not kept from an earlier one): write what the design exposes (gains, discrete
    /// matrices) to the store and return the initial estimate `x̂₀`.
    fn initialize(d: &Self::Design, computed: bool, store: &mut Store, log: &Logger) -> [f64; N];
    /// At a sample instant: update the estimate `state.x` from the measurements in `store`
    /// and the command `state.u` applied since the last instant.
    fn observe(d: &Self::Design, state: &mut ObserverState<N>, store: &Store);
    /// The command from the estimate and the references in `store`.
    fn control(d: &Self::Design, state: &ObserverState<N>, store: &Store) -> f64;
    /// Write the command and the estimate shown with it to the outputs.
    fn publish(d: &Self::Design, state: &ObserverState<N>, store: &mut Store);
}

/// A controller's design, held by the parameters it was computed from, and its state.
pub struct Controller<L: Law<N>, const N: usize> {
    design: ByParameters<L::Design>,
    state: ObserverState<N>,
}

impl<L: Law<N>, const N: usize> Clone for Controller<L, N> {
    fn clone(&self) -> Self {
        Controller {
            design: self.design.clone(),
            state: self.state,
        }
    }
}

impl<L: Law<N>, const N: usize> Default for Controller<L, N> {
    fn default() -> Self {
        Controller {
            design: ByParameters::default(),
            state: ObserverState::start([0.0; N]),
        }
    }
}

impl<L: Law<N>, const N: usize> Controller<L, N> {
    /// The design in use: initialization computes it and a restore again, and no step runs
    /// before one of them.
    pub fn design(&self) -> &L::Design {
        held(&self.design)
    }

    /// The design for the parameters in `store`, and whether it was computed now (a parameter
    /// changed since the last call, or there was none).
    fn design_for(&mut self, store: &Store) -> Result<(&L::Design, bool), String> {
        let mut computed = false;
        let d = self.design.get_or_try(L::VARIABLES, store, |store| {
            computed = true;
            L::design(store)
        })?;
        Ok((d, computed))
    }

    /// The end of initialization: the estimate `x`, the first command from it, the outputs.
    fn start(&mut self, x: [f64; N], store: &mut Store) {
        self.state = ObserverState::start(x);
        let u = L::control(self.design(), &self.state, store);
        self.state.u = u;
        L::publish(self.design(), &self.state, store);
    }
}

impl<L: Law<N>, const N: usize> Model for Controller<L, N> {
    const INFO: ModelInfo = L::INFO;
    const VARIABLES: &'static [Variable] = L::VARIABLES;
    /// What [`ObserverState::save`] writes, the same for every law.
    const STATE_VERSION: u32 = 1;

    fn new(_store: &Store) -> Self {
        Self::default()
    }

    fn initialize(&mut self, store: &mut Store, log: &Logger) -> Result<(), String> {
        let (d, computed) = self.design_for(store)?;
        let x = L::initialize(d, computed, store, log);
        self.start(x, store);
        Ok(())
    }

    /// The sample instants in `[t, t + h]` at the sample time the parameter holds. Without a
    /// design (an FMU state restored with parameters the design refuses, its machine state
    /// forged past initialization) the step is an error naming why, not a panic.
    fn do_step(&mut self, store: &mut Store, t: f64, h: f64, _: &Logger) -> Result<Step, String> {
        if self.design.get().is_none() {
            if let Err(e) = self.design.get_or_try(L::VARIABLES, store, L::design) {
                return Err(format!(
                    "no design for the parameters of the restored FMU state: {e}"
                ));
            }
        }
        let ts = store.real(L::SAMPLE_TIME);
        Ok(Sampled::step(self, store, t, h, ts))
    }

    /// The state (the design is derived from the parameters).
    fn save(&self, out: &mut Writer) {
        self.state.save(out);
    }

    /// Parameters are fixed after initialization, so a state taken after it designs again as
    /// it did then. One taken before may hold parameters that initialization will still
    /// refuse: then no design is held, and no step runs before initialization designs.
    fn restore(&mut self, store: &Store, input: &mut Reader) -> Result<(), String> {
        self.state = ObserverState::restore(input)?;
        let _ = self.design.get_or_try(L::VARIABLES, store, L::design);
        Ok(())
    }
}

/// The design held: computed at initialization and on restore, before any step.
fn held<D>(design: &ByParameters<D>) -> &D {
    design
        .get()
        .expect("designed at initialization or on restore")
}

impl<L: Law<N>, const N: usize> Sampled for Controller<L, N> {
    fn clock(&mut self) -> &mut SampleClock {
        &mut self.state.clock
    }

    fn sample(&mut self, store: &Store, _ts: f64) {
        let d = held(&self.design);
        L::observe(d, &mut self.state, store);
        self.state.u = L::control(d, &self.state, store);
    }

    fn publish(&self, store: &mut Store) {
        L::publish(self.design(), &self.state, store);
    }
}
