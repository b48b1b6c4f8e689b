//! `[[plots]]`: the time-series views a recording opens on, declared in the scenario.
//!
//! A recording holds every recorded channel; the plots say which few of them answer the
//! scenario's question, in which order, and together with what. Each `[[plots]]` table is one
//! time-series view beside the 3-D view, in declared order:
//!
//! ```toml
//! [[plots]]
//! title = "depth"                          # the view's name (unique in the file)
//! series = ["plant.z", "mfc.z_model"]      # recorded `instance.variable`s or probe names
//! unit = "m"                               # optional: shown as "depth [m]"; checked against
//!                                          # the unit each variable declares
//! labels = ["vehicle", "reference model"]  # optional: legend names, one per series
//! ```
//!
//! A series must be recorded: a probe, or a variable in its instance's `record` list (the
//! default `["@outputs"]` records every output; inputs need `"@inputs"` or their name). When
//! `unit` is omitted and the variables of a plot declare one common unit, that unit is shown.
//! Legend names belong to the series (a recorded entity has one name), so a series labelled in
//! two plots must get the same label in both; unlabelled series are named `instance.variable`.
//!
//! Checks happen in two places, both with `file:line:col` errors naming the plot and the series:
//! [`check`] when the scenario is parsed (shape, instances, probes) and [`resolve`] once the
//! master knows what is recorded (variables, units). A scenario without `[[plots]]` gets
//! [`defaults`].

use crate::master::Layout;
use crate::scenario::{Scenario, ScenarioError, VarRef};
use serde::Deserialize;
use serde_spanned::Spanned;

/// One `[[plots]]` table as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlotSpec {
    pub title: Spanned<String>,
    pub series: Spanned<Vec<Spanned<String>>>,
    pub unit: Option<Spanned<String>>,
    pub labels: Option<Spanned<Vec<String>>>,
}

/// A plot resolved against the recorded layout.
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    /// The title as declared.
    pub title: String,
    /// The view's name: the title, with `[unit]` when the unit is known.
    pub name: String,
    /// Columns of the layout (channels, then probes), in declared order.
    pub series: Vec<usize>,
    /// The legend name of each series (`None`: `instance.variable` or the probe's name).
    pub labels: Vec<Option<String>>,
}

/// Shape checks at parse time: a non-empty unique title, at least one series, one label per
/// series, and each series a probe or `instance.variable` of a declared instance.
pub fn check(sc: &Scenario) -> Result<(), ScenarioError> {
    let plots = &sc.plots;
    for (k, p) in plots.iter().enumerate() {
        let title = p.title.get_ref();
        if title.trim().is_empty() {
            return Err(sc.error(p.title.span(), "plot title must not be empty"));
        }
        if plots[..k].iter().any(|q| q.title.get_ref() == title) {
            return Err(sc.error(p.title.span(), format!("plot '{title}' is declared twice")));
        }
        let series = p.series.get_ref();
        if series.is_empty() {
            return Err(sc.error(p.series.span(), format!("plot '{title}' has no series")));
        }
        if let Some(labels) = &p.labels {
            if labels.get_ref().len() != series.len() {
                return Err(sc.error(
                    labels.span(),
                    format!(
                        "plot '{title}': {} labels for {} series (one label per series)",
                        labels.get_ref().len(),
                        series.len()
                    ),
                ));
            }
        }
        for (j, s) in series.iter().enumerate() {
            let name = s.get_ref();
            if series[..j].iter().any(|t| t.get_ref() == name) {
                return Err(sc.error(
                    s.span(),
                    format!("plot '{title}': series '{name}' appears twice"),
                ));
            }
            if sc.probes.iter().any(|pr| pr.name.get_ref() == name) {
                continue;
            }
            let Some(r) = VarRef::parse(name) else {
                return Err(sc.error(
                    s.span(),
                    format!("plot '{title}': series '{name}' is neither a probe nor 'instance.variable'"),
                ));
            };
            if sc.instance(&r.instance).is_none() {
                let names: Vec<&str> = sc
                    .instances
                    .iter()
                    .map(|(n, _)| n.get_ref().as_str())
                    .collect();
                return Err(sc.error(
                    s.span(),
                    format!(
                        "plot '{title}': series '{name}' names unknown instance '{}' (instances: {})",
                        r.instance,
                        names.join(", ")
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Resolve the scenario's plots against what the master records: every series must be a
/// column, a declared unit must match the variables' units, and a series keeps one label.
pub fn resolve(sc: &Scenario, layout: &Layout) -> Result<Vec<Plot>, ScenarioError> {
    let mut plots: Vec<Plot> = Vec::new();
    let mut labelled: Vec<(usize, String, String)> = Vec::new(); // column, label, plot title
    for p in &sc.plots {
        let title = p.title.get_ref();
        let mut series = Vec::new();
        for s in p.series.get_ref() {
            let name = s.get_ref();
            let column = layout.column(name).ok_or_else(|| {
                let inst = VarRef::parse(name).map(|r| r.instance).unwrap_or_default();
                sc.error(
                    s.span(),
                    format!(
                        "plot '{title}': series '{name}' is not a recorded variable of '{inst}' \
                         (check the name, or add it or \"@inputs\" to [instances.{inst}] record)"
                    ),
                )
            })?;
            series.push(column);
        }
        let units = series_units(layout, &series);
        let unit = match &p.unit {
            Some(u) => {
                if let Some((c, declared)) = units.iter().find(|(_, d)| d != u.get_ref()) {
                    return Err(sc.error(
                        u.span(),
                        format!(
                            "plot '{title}': unit '{}' but {} is in '{declared}'",
                            u.get_ref(),
                            layout.channel_name(*c)
                        ),
                    ));
                }
                Some(u.get_ref().clone())
            }
            None => common(units.iter().map(|(_, d)| d.as_str())).map(str::to_string),
        };
        let labels: Vec<Option<String>> = match &p.labels {
            Some(l) => l.get_ref().iter().cloned().map(Some).collect(),
            None => vec![None; series.len()],
        };
        for (&c, label) in series.iter().zip(&labels) {
            let Some(label) = label else { continue };
            if let Some((_, other, in_plot)) =
                labelled.iter().find(|(k, l, _)| *k == c && l != label)
            {
                let span = p.labels.as_ref().map(|l| l.span()).unwrap_or(0..0);
                return Err(sc.error(
                    span,
                    format!(
                        "plot '{title}': series '{}' is labelled '{label}' here but '{other}' in plot '{in_plot}' (a series has one legend name)",
                        column_name(layout, c)
                    ),
                ));
            }
            labelled.push((c, label.clone(), title.clone()));
        }
        plots.push(Plot {
            title: title.clone(),
            name: view_name(title, unit.as_deref()),
            series,
            labels,
        });
    }
    Ok(plots)
}

/// The plots of a scenario that declares none: for each vehicle (an instance with outputs
/// `x y z phi theta psi`) its depth, pitch and heading (with a reference model's `z_model`,
/// `theta_model`, `psi_model` beside them when recorded), its stern-plane and rudder commands
/// with their actual positions; then one plot of all probes. Without a vehicle, one plot of
/// each instance's recorded outputs. Series that are not recorded are left out.
pub fn defaults(layout: &Layout) -> Vec<Plot> {
    let mut plots = Vec::new();
    let vehicles: Vec<&str> = layout
        .instances
        .iter()
        .filter(|i| {
            ["x", "y", "z", "phi", "theta", "psi"]
                .iter()
                .all(|v| i.outputs.iter().any(|o| o == v))
        })
        .map(|i| i.name.as_str())
        .collect();
    let models: Vec<&str> = layout
        .instances
        .iter()
        .filter(|i| i.outputs.iter().any(|o| o == "z_model"))
        .map(|i| i.name.as_str())
        .collect();
    for v in &vehicles {
        let prefix = if vehicles.len() > 1 {
            format!("{v} ")
        } else {
            String::new()
        };
        for (title, var) in [("depth", "z"), ("pitch", "theta"), ("heading", "psi")] {
            let mut names = vec![format!("{v}.{var}")];
            names.extend(models.iter().map(|m| format!("{m}.{var}_model")));
            plots.extend(plot_of(layout, &format!("{prefix}{title}"), &names));
        }
        for (title, var) in [("stern plane", "delta_s"), ("rudder", "delta_r")] {
            let names = [format!("{v}.{var}_cmd"), format!("{v}.{var}")];
            plots.extend(plot_of(layout, &format!("{prefix}{title}"), &names));
        }
    }
    if vehicles.is_empty() {
        for (i, inst) in layout.instances.iter().enumerate() {
            let names: Vec<String> = layout
                .channels
                .iter()
                .filter(|c| c.instance == i && inst.outputs.contains(&c.variable))
                .map(|c| format!("{}.{}", inst.name, c.variable))
                .collect();
            plots.extend(plot_of(layout, &format!("{} outputs", inst.name), &names));
        }
    }
    plots.extend(plot_of(layout, "probes", &layout.probes));
    plots
}

/// A default plot of those `names` that are recorded; `None` when none is.
fn plot_of(layout: &Layout, title: &str, names: &[String]) -> Option<Plot> {
    let series: Vec<usize> = names.iter().filter_map(|n| layout.column(n)).collect();
    if series.is_empty() {
        return None;
    }
    let units = series_units(layout, &series);
    let unit = common(units.iter().map(|(_, d)| d.as_str()));
    Some(Plot {
        title: title.to_string(),
        name: view_name(title, unit),
        labels: vec![None; series.len()],
        series,
    })
}

/// The legend name of every column: its label in a plot, else `instance.variable` or the
/// probe's name.
pub fn legend_names(layout: &Layout, plots: &[Plot]) -> Vec<String> {
    let mut names: Vec<String> = (0..layout.channels.len() + layout.probes.len())
        .map(|c| column_name(layout, c))
        .collect();
    for p in plots {
        for (&c, label) in p.series.iter().zip(&p.labels) {
            if let Some(l) = label {
                names[c] = l.clone();
            }
        }
    }
    names
}

fn column_name(layout: &Layout, c: usize) -> String {
    match c.checked_sub(layout.channels.len()) {
        Some(p) => layout.probes[p].clone(),
        None => layout.channel_name(c),
    }
}

/// (column, unit) of the series that are variables declaring a unit.
fn series_units(layout: &Layout, series: &[usize]) -> Vec<(usize, String)> {
    series
        .iter()
        .filter_map(|&c| {
            let unit = layout.channels.get(c)?.unit.as_deref()?;
            (!unit.is_empty()).then(|| (c, unit.to_string()))
        })
        .collect()
}

/// The one unit all of `units` share, if any.
fn common<'a>(mut units: impl Iterator<Item = &'a str>) -> Option<&'a str> {
    let first = units.next()?;
    units.all(|u| u == first).then_some(first)
}

fn view_name(title: &str, unit: Option<&str>) -> String {
    match unit {
        Some(u) if u != "1" => format!("{title} [{u}]"),
        _ => title.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    const BASE: &str = "stop_time = 1.0\nstep = 0.1\n[instances.plant]\nfmu = \"x.fmu\"\n[[probes]]\nname = \"err\"\nexpr = \"plant.z - 1\"\n";

    fn parse_err(plots: &str) -> ScenarioError {
        Scenario::parse(Path::new("s.toml"), format!("{BASE}{plots}")).unwrap_err()
    }

    #[test]
    fn declared_plots_parse_in_order() {
        let s = Scenario::parse(
            Path::new("s.toml"),
            format!("{BASE}[[plots]]\ntitle = \"depth\"\nseries = [\"plant.z\", \"err\"]\nunit = \"m\"\n[[plots]]\ntitle = \"pitch\"\nseries = [\"plant.theta\"]\n"),
        )
        .unwrap();
        let titles: Vec<&str> = s.plots.iter().map(|p| p.title.get_ref().as_str()).collect();
        assert_eq!(titles, ["depth", "pitch"]);
    }

    #[test]
    fn shape_errors_name_the_plot_and_the_series_at_their_line() {
        let e = parse_err("[[plots]]\ntitle = \"depth\"\nseries = [\"ctl.z\"]\n");
        assert_eq!(e.line, 10, "{e}");
        assert!(
            e.message.contains("plot 'depth'") && e.message.contains("'ctl.z'"),
            "{e}"
        );
        assert!(e.message.contains("instances: plant"), "{e}");
        let e = parse_err("[[plots]]\ntitle = \"errors\"\nseries = [\"nope\"]\n");
        assert!(
            e.message
                .contains("plot 'errors': series 'nope' is neither a probe"),
            "{e}"
        );
        let e = parse_err(
            "[[plots]]\ntitle = \"d\"\nseries = [\"plant.z\"]\nlabels = [\"a\", \"b\"]\n",
        );
        assert_eq!(e.line, 11, "{e}");
        assert!(e.message.contains("2 labels for 1 series"), "{e}");
        let e = parse_err("[[plots]]\ntitle = \"d\"\nseries = []\n");
        assert!(e.message.contains("plot 'd' has no series"), "{e}");
        let e = parse_err("[[plots]]\ntitle = \"d\"\nseries = [\"err\"]\n[[plots]]\ntitle = \"d\"\nseries = [\"err\"]\n");
        assert_eq!(e.line, 12, "{e}");
        assert!(e.message.contains("declared twice"), "{e}");
        let e = parse_err("[[plots]]\ntitle = \"d\"\nseries = [\"err\"]\ncolour = 1\n");
        assert!(e.message.contains("colour"), "{e}");
    }

    #[test]
    fn common_unit() {
        assert_eq!(common(["m", "m"].into_iter()), Some("m"));
        assert_eq!(common(["m", "rad"].into_iter()), None);
        assert_eq!(common(std::iter::empty()), None);
        assert_eq!(view_name("depth", Some("m")), "depth [m]");
        assert_eq!(view_name("errors", None), "errors");
    }
}
