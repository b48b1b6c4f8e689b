//! The evaluation order of the connected variables, or the algebraic loop that prevents one.
//!
//! A node per connected output and input; edges output → input (connections) and input →
//! output inside an FMU when the output depends directly on that input (direct feedthrough;
//! an omitted `dependencies` attribute means "all inputs"). Outputs with `dependencies=""`
//! (plant states) have no incoming edges, so they are read first and break the loop — the
//! Gauss-Seidel order in which a controller's feedthrough output is computed from the plant's
//! current state. A cycle that remains is a true algebraic loop, reported with its nodes.
//!
//! Two orders are computed: the run-time one from `ModelStructure/Outputs`, and the one for
//! the exchange in Initialization Mode from `ModelStructure/InitialUnknowns` (an output not
//! listed there has an exact start value and depends on nothing). At initialization a loop is
//! not fatal by itself: the exchange is repeated until it settles, in the run-time order.

use super::plan::{Plan, Span, VarId};
use crate::model_description::{Causality, ModelDescription};
use std::collections::HashMap;

/// A connected variable: read from its FMU (`Out`) or written to it (`In`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Node {
    Out(VarId),
    In(VarId),
}

impl Node {
    pub fn var(self) -> VarId {
        match self {
            Node::Out(v) | Node::In(v) => v,
        }
    }
}

/// A cycle: each node depends on the one before it, and the first on the last.
#[derive(Debug, Clone, PartialEq)]
pub struct AlgebraicLoop(pub Vec<Node>);

/// Order the nodes of `connections` (`(output, input)` pairs) so that every node comes after
/// the nodes it depends on; `feeds_through(output, input)` says whether an output depends
/// directly on an input of the same instance. Among the nodes that are ready, one of the same
/// instance and direction as the node before comes first (so the master makes one get or set
/// call per instance where the dependencies allow, not one per connection); other ties keep
/// the connections' order.
pub fn order(
    connections: &[(VarId, VarId)],
    feeds_through: &dyn Fn(VarId, VarId) -> bool,
) -> Result<Vec<Node>, AlgebraicLoop> {
    let mut nodes: Vec<Node> = Vec::new();
    let mut index: HashMap<Node, usize> = HashMap::new();
    let mut add = |n: Node, nodes: &mut Vec<Node>| -> usize {
        *index.entry(n).or_insert_with(|| {
            nodes.push(n);
            nodes.len() - 1
        })
    };
    let mut edges: Vec<(usize, usize)> = Vec::new();
    for &(from, to) in connections {
        let a = add(Node::Out(from), &mut nodes);
        let b = add(Node::In(to), &mut nodes);
        edges.push((a, b));
    }
    for (o, &out) in nodes.iter().enumerate() {
        let Node::Out(ov) = out else { continue };
        for (i, &inp) in nodes.iter().enumerate() {
            if let Node::In(iv) = inp {
                if iv.instance == ov.instance && feeds_through(ov, iv) {
                    edges.push((i, o));
                }
            }
        }
    }
    let group = |n: &Node| match *n {
        Node::Out(v) => (v.instance, true),
        Node::In(v) => (v.instance, false),
    };
    let groups: Vec<(usize, bool)> = nodes.iter().map(group).collect();
    let (sorted, left) = kahn(&groups, &edges);
    if sorted.len() < nodes.len() {
        let mut cycle: Vec<Node> = find_cycle(&left, &edges)
            .into_iter()
            .map(|v| nodes[v])
            .collect();
        // Start the report at an output (the first in variable order), as a reader follows it.
        let first = (0..cycle.len()).filter(|&k| matches!(cycle[k], Node::Out(_)));
        if let Some(k) = first.min_by_key(|&k| cycle[k].var()) {
            cycle.rotate_left(k);
        }
        return Err(AlgebraicLoop(cycle));
    }
    Ok(sorted.into_iter().map(|v| nodes[v]).collect())
}

/// Topological sort of the nodes `0..groups.len()`: of the ready nodes, the lowest one in the
/// group of the node emitted last, else the lowest. Returns the order and, per node, whether it
/// was left over (on or behind a cycle).
fn kahn<G: PartialEq>(groups: &[G], edges: &[(usize, usize)]) -> (Vec<usize>, Vec<bool>) {
    let n = groups.len();
    let mut indeg = vec![0usize; n];
    let mut succ = vec![Vec::new(); n];
    for &(a, b) in edges {
        indeg[b] += 1;
        succ[a].push(b);
    }
    let mut ready: std::collections::BTreeSet<usize> = (0..n).filter(|&v| indeg[v] == 0).collect();
    let mut order: Vec<usize> = Vec::new();
    while let Some(&lowest) = ready.first() {
        let v = order
            .last()
            .and_then(|&last| ready.iter().copied().find(|&r| groups[r] == groups[last]))
            .unwrap_or(lowest);
        ready.remove(&v);
        order.push(v);
        for &s in &succ[v] {
            indeg[s] -= 1;
            if indeg[s] == 0 {
                ready.insert(s);
            }
        }
    }
    (order, indeg.iter().map(|&d| d > 0).collect())
}

/// Walk predecessors inside the left-over subgraph until a node repeats: that is a cycle.
/// Every left-over node has a left-over predecessor, so the walk cannot stop.
fn find_cycle(left: &[bool], edges: &[(usize, usize)]) -> Vec<usize> {
    let n = left.len();
    let mut pred = vec![Vec::new(); n];
    for &(a, b) in edges {
        if left[a] && left[b] {
            pred[b].push(a);
        }
    }
    let Some(mut v) = (0..n).find(|&v| left[v]) else {
        return Vec::new();
    };
    let mut seen = vec![usize::MAX; n];
    let mut path = Vec::new();
    while seen[v] == usize::MAX {
        seen[v] = path.len();
        path.push(v);
        v = pred[v][0];
    }
    let mut cycle = path[seen[v]..].to_vec();
    cycle.reverse();
    cycle
}

/// Both evaluation orders of a plan.
#[derive(Debug, Clone)]
pub struct Wiring {
    pub run: Vec<Node>,
    /// The initialization order: by InitialUnknowns when they form no loop, else `run`.
    pub init: Vec<Node>,
    /// The loop among the InitialUnknowns dependencies, named, if there is one.
    pub init_loop: Option<String>,
}

impl Wiring {
    /// Order `plan`'s connections with the dependencies `models` declare. A run-time
    /// algebraic loop is an error at the span of one of its connections.
    pub fn new(plan: &Plan, models: &[&ModelDescription]) -> Result<Self, (Span, String)> {
        let pairs: Vec<(VarId, VarId)> = plan.connections.iter().map(|c| (c.from, c.to)).collect();
        let run_deps = |o: VarId, i: VarId| {
            models[o.instance]
                .output_dependencies(o.variable)
                .contains(&i.variable)
        };
        let run = order(&pairs, &run_deps).map_err(|l| {
            let msg = format!(
                "algebraic loop: {} (each output depends directly on the input before it; \
                 break it with an FMU whose output has dependencies=\"\")",
                name_loop(plan, models, &l)
            );
            (loop_span(plan, &l), msg)
        })?;
        let init_deps =
            |o: VarId, i: VarId| initial_dependency(models[o.instance], o.variable, i.variable);
        Ok(match order(&pairs, &init_deps) {
            Ok(init) => Self {
                run,
                init,
                init_loop: None,
            },
            Err(l) => Self {
                init: run.clone(),
                run,
                init_loop: Some(name_loop(plan, models, &l)),
            },
        })
    }
}

/// Does output `out` depend on input `inp` in Initialization Mode? Per InitialUnknowns: an
/// omitted `dependencies` means all knowns; an output not listed has an exact start value.
fn initial_dependency(md: &ModelDescription, out: usize, inp: usize) -> bool {
    match md.initial_unknowns.iter().find(|u| u.variable == out) {
        Some(u) => match &u.dependencies {
            Some(d) => d.contains(&inp),
            None => md.variables[inp].causality == Causality::Input,
        },
        None => false,
    }
}

/// `a.y -> b.u -> b.y -> a.u -> a.y`.
fn name_loop(plan: &Plan, models: &[&ModelDescription], l: &AlgebraicLoop) -> String {
    let name = |n: &Node| {
        let v = n.var();
        let inst = &plan.instances[v.instance].name;
        format!("{inst}.{}", models[v.instance].variables[v.variable].name)
    };
    let mut names: Vec<String> = l.0.iter().map(name).collect();
    names.extend(names.first().cloned());
    names.join(" -> ")
}

/// The span of the first connection on the loop.
fn loop_span(plan: &Plan, l: &AlgebraicLoop) -> Span {
    let on_loop = |c: &&super::plan::Connection| {
        l.0.contains(&Node::Out(c.from)) && l.0.contains(&Node::In(c.to))
    };
    plan.connections
        .iter()
        .find(on_loop)
        .map(|c| c.span.clone())
        .unwrap_or(0..0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(instance: usize, variable: usize) -> VarId {
        VarId { instance, variable }
    }

    /// Instance 0 is a plant (outputs depend on nothing), instance 1 a controller whose
    /// output 10 feeds through from its input 11.
    fn plant_and_controller(o: VarId, i: VarId) -> bool {
        o.instance == 1 && o.variable == 10 && i.variable == 11
    }

    #[test]
    fn feedthrough_output_comes_after_the_input_it_depends_on() {
        // Listed "wrong way round": controller → plant first.
        let conns = [(v(1, 10), v(0, 1)), (v(0, 2), v(1, 11))];
        let order = order(&conns, &plant_and_controller).unwrap();
        let pos = |n: Node| order.iter().position(|&m| m == n).unwrap();
        assert_eq!(order.len(), 4);
        assert!(pos(Node::Out(v(0, 2))) < pos(Node::In(v(1, 11))));
        assert!(pos(Node::In(v(1, 11))) < pos(Node::Out(v(1, 10))));
        assert!(pos(Node::Out(v(1, 10))) < pos(Node::In(v(0, 1))));
    }

    #[test]
    fn without_dependencies_the_connections_order_is_kept() {
        let conns = [(v(0, 1), v(1, 1)), (v(1, 2), v(0, 2))];
        let order = order(&conns, &|_, _| false).unwrap();
        assert_eq!(
            order,
            [
                Node::Out(v(0, 1)),
                Node::In(v(1, 1)),
                Node::Out(v(1, 2)),
                Node::In(v(0, 2))
            ]
        );
    }

    #[test]
    fn nodes_of_one_instance_and_direction_are_grouped_where_dependencies_allow() {
        // dive_pid's shape: commands controller -> plant listed first, one per connection,
        // then measurements plant -> controller; no feedthrough anywhere.
        let conns = [
            (v(1, 10), v(0, 1)),
            (v(1, 11), v(0, 2)),
            (v(0, 20), v(1, 0)),
            (v(0, 21), v(1, 1)),
        ];
        let order = order(&conns, &|_, _| false).unwrap();
        assert_eq!(
            order,
            [
                Node::Out(v(1, 10)),
                Node::Out(v(1, 11)),
                Node::In(v(0, 1)),
                Node::In(v(0, 2)),
                Node::Out(v(0, 20)),
                Node::Out(v(0, 21)),
                Node::In(v(1, 0)),
                Node::In(v(1, 1)),
            ]
        );
        // With feedthrough the grouping gives way: the controller's output 10 depends on its
        // input 0, so it is read only after that input is written.
        let feeds = |o: VarId, i: VarId| o == v(1, 10) && i == v(1, 0);
        let order = super::order(&conns, &feeds).unwrap();
        let pos = |n: Node| order.iter().position(|&m| m == n).unwrap();
        assert!(pos(Node::Out(v(0, 20))) < pos(Node::In(v(1, 0))));
        assert!(pos(Node::In(v(1, 0))) < pos(Node::Out(v(1, 10))));
        assert!(pos(Node::Out(v(1, 10))) < pos(Node::In(v(0, 1))));
    }

    #[test]
    fn two_feedthrough_blocks_in_a_ring_are_a_loop_with_every_node() {
        let conns = [(v(0, 1), v(1, 0)), (v(1, 1), v(0, 0))];
        let l = order(&conns, &|o, i| o.variable == 1 && i.variable == 0).unwrap_err();
        assert_eq!(l.0.len(), 4, "{l:?}");
        for n in [
            Node::Out(v(0, 1)),
            Node::In(v(1, 0)),
            Node::Out(v(1, 1)),
            Node::In(v(0, 0)),
        ] {
            assert!(l.0.contains(&n), "{n:?} missing from {l:?}");
        }
        // Each node depends on the one before it, starting at the first output.
        assert_eq!(
            l.0,
            [
                Node::Out(v(0, 1)),
                Node::In(v(1, 0)),
                Node::Out(v(1, 1)),
                Node::In(v(0, 0))
            ]
        );
    }

    #[test]
    fn a_loop_behind_an_acyclic_part_reports_only_the_cycle() {
        // 2.y -> 0.u starts a chain into the 0 <-> 1 ring; 2 is not on the loop.
        let conns = [(v(2, 1), v(0, 5)), (v(0, 1), v(1, 0)), (v(1, 1), v(0, 0))];
        let feeds = |o: VarId, i: VarId| o.variable == 1 && (i.variable == 0 || i.variable == 5);
        let l = order(&conns, &feeds).unwrap_err();
        assert!(l.0.iter().all(|n| n.var().instance != 2), "{l:?}");
        assert_eq!(l.0.len(), 4, "{l:?}");
    }
}
