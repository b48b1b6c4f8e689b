//! What a model derives from its parameters (a controller design), kept
//! until a parameter changes.
//!
//! In Initialization Mode the layer re-runs [`crate::Model::initialize`] on
//! every read so that outputs and calculated parameters follow the values set;
//! a design (ZOH, Riccati equations) costs far more than a read, so a model
//! keeps it here and recomputes it only when a parameter's value differs from
//! those it was computed from. Shared (`Arc`) by the copies FMU states take.

use crate::variables::{Causality, Store, Value, Variable};
use std::sync::Arc;

/// A value computed from every `parameter` of a table, and those parameters.
pub struct ByParameters<T> {
    held: Option<Arc<(Vec<Value>, T)>>,
}

impl<T> Default for ByParameters<T> {
    fn default() -> Self {
        ByParameters { held: None }
    }
}

impl<T> Clone for ByParameters<T> {
    fn clone(&self) -> Self {
        ByParameters {
            held: self.held.clone(),
        }
    }
}

/// The values of `table`'s parameters in `store`, in table order.
fn parameters<'a>(table: &'a [Variable], store: &'a Store) -> impl Iterator<Item = &'a Value> {
    table
        .iter()
        .zip(store.values())
        .filter(|(v, _)| v.causality == Causality::Parameter)
        .map(|(_, x)| x)
}

impl<T> ByParameters<T> {
    /// The value held, whatever the parameters are now (`None` before the
    /// first computation, e.g. in an instance restored from serialized state).
    pub fn get(&self) -> Option<&T> {
        self.held.as_deref().map(|(_, x)| x)
    }

    /// The value for the parameters of `table` in `store`: the one held if
    /// they equal those it was computed from, else `compute(store)`, which is
    /// then held. After an error nothing is held.
    pub fn get_or_try<E>(
        &mut self,
        table: &[Variable],
        store: &Store,
        compute: impl FnOnce(&Store) -> Result<T, E>,
    ) -> Result<&T, E> {
        let current = self
            .held
            .as_deref()
            .is_some_and(|(key, _)| key.iter().eq(parameters(table, store)));
        if !current {
            self.held = None;
            let value = compute(store)?;
            let key = parameters(table, store).cloned().collect();
            self.held = Some(Arc::new((key, value)));
        }
        Ok(self.get().expect("held just now"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::Vr;

    const TABLE: &[Variable] = &[
        Variable::parameter("gain", 2.0),
        Variable::input("u", 0.0),
        Variable::parameter("offset", 1.0),
    ];

    #[test]
    fn computes_once_per_parameter_set_and_not_on_input_changes() {
        let mut store = Store::from_table(TABLE);
        let mut cache = ByParameters::default();
        let mut runs = 0;
        let design = |store: &Store, runs: &mut i32| -> Result<f64, String> {
            *runs += 1;
            Ok(store.real(0) * 10.0 + store.real(2))
        };
        assert!(cache.get().is_none());
        for _ in 0..3 {
            let x = *cache
                .get_or_try(TABLE, &store, |s| design(s, &mut runs))
                .unwrap();
            assert_eq!(x, 21.0);
        }
        assert_eq!(runs, 1, "same parameters: computed once");
        store.set_real(1 as Vr, 5.0);
        cache
            .get_or_try(TABLE, &store, |s| design(s, &mut runs))
            .unwrap();
        assert_eq!(runs, 1, "an input is not a key");
        store.set_real(2 as Vr, 3.0);
        let x = *cache
            .get_or_try(TABLE, &store, |s| design(s, &mut runs))
            .unwrap();
        assert_eq!((x, runs), (23.0, 2), "a parameter changed: computed again");
        let copy = cache.clone();
        store.set_real(0, f64::NAN);
        let failed = cache.get_or_try(TABLE, &store, |_| Err::<f64, _>("no design".to_string()));
        assert_eq!(failed.unwrap_err(), "no design");
        assert_eq!(cache.get(), None, "an error holds nothing");
        assert_eq!(copy.get(), Some(&23.0), "a copy keeps its value");
    }
}
