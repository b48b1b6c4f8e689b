//! The evaluation order of the connected variables at a communication point: when each
//! connected output is read and each connected input written, relative to each other and to
//! the reading of the recorded variables. The two algorithms are two such orders of the same
//! operations, compiled by `super::transfer` and run by the same loop.
//!
//! A node per connected output and input; edges output → input (connections) and input →
//! output inside an FMU when the output depends directly on that input (direct feedthrough;
//! an omitted `dependencies` attribute means "all inputs").
//!
//! - **Gauss-Seidel** (the default): the nodes in dependency order. Outputs with
//!   `dependencies=""` (plant states) have no incoming edges, so they are read first, and a
//!   controller's feedthrough output is computed from the plant's current state. A cycle that
//!   remains is a real algebraic loop: it is cut at one of its connections, whose input is then
//!   written before its output is read, i.e. with the value of the previous communication point
//!   (a one-step delay). The cut goes into the instance of the loop that comes first in the
//!   scenario's instance order, so the loop's instances are evaluated in that order. Cuts repeat
//!   until no loop is left; [`Wiring::delayed`] names the connections that carry a delay.
//! - **Jacobi**: every connected output is read, then the recorded variables, then every input
//!   is written, whatever the dependencies: each instance steps on the values its neighbours
//!   had at the previous communication point, as libcosim's fixed-step algorithm does, and a
//!   row shows what each instance reported after its step (what libcosim's observers see).
//!
//! Two orders are computed: the run-time one from `ModelStructure/Outputs`, and the one for
//! the exchange in Initialization Mode from `ModelStructure/InitialUnknowns` (an output not
//! listed there has an exact start value and depends on nothing). At initialization a loop is
//! not fatal by itself: the exchange is repeated until it settles, in the Gauss-Seidel order
//! of the run-time dependencies. Both algorithms initialize the same way.

use super::plan::{Plan, VarId};
use crate::model_description::{Causality, ModelDescription};
use crate::scenario::Algorithm;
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

/// The nodes of `connections` (`(output, input)` pairs), each once, in the order the
/// connections first name them, and per connection the indices of its two nodes.
fn nodes_of(connections: &[(VarId, VarId)]) -> (Vec<Node>, Vec<(usize, usize)>) {
    let mut nodes: Vec<Node> = Vec::new();
    let mut index: HashMap<Node, usize> = HashMap::new();
    let mut add = |n: Node, nodes: &mut Vec<Node>| -> usize {
        *index.entry(n).or_insert_with(|| {
            nodes.push(n);
            nodes.len() - 1
        })
    };
    let ends = connections
        .iter()
        .map(|&(from, to)| {
            let a = add(Node::Out(from), &mut nodes);
            (a, add(Node::In(to), &mut nodes))
        })
        .collect();
    (nodes, ends)
}

/// Order the nodes of `connections` (`(output, input)` pairs) so that every node comes after
/// the nodes it depends on; `feeds_through(output, input)` says whether an output depends
/// directly on an input of the same instance, and a connection `cut[c]` imposes no order
/// between its two ends. Among the nodes that are ready, one of the same instance and
/// direction as the node before comes first (so the master makes one get or set call per
/// instance where the dependencies allow, not one per connection); other ties keep the
/// connections' order.
pub fn order(
    connections: &[(VarId, VarId)],
    cut: &[bool],
    feeds_through: &dyn Fn(VarId, VarId) -> bool,
) -> Result<Vec<Node>, AlgebraicLoop> {
    let (nodes, ends) = nodes_of(connections);
    let mut edges: Vec<(usize, usize)> = ends
        .into_iter()
        .zip(cut)
        .filter(|(_, &cut)| !cut)
        .map(|(e, _)| e)
        .collect();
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

/// The Gauss-Seidel order of `connections` under the dependencies `feeds_through`, with each
/// algebraic loop cut at one connection (see the module doc), and the connections whose input
/// comes before their output in that order: the ones that carry a one-step delay.
pub fn gauss_seidel(
    connections: &[(VarId, VarId)],
    feeds_through: &dyn Fn(VarId, VarId) -> bool,
) -> (Vec<Node>, Vec<usize>) {
    let mut cut = vec![false; connections.len()];
    loop {
        match order(connections, &cut, feeds_through) {
            Ok(nodes) => {
                let at = |n: Node| nodes.iter().position(|&m| m == n);
                let delayed = (0..connections.len())
                    .filter(|&c| {
                        let (from, to) = connections[c];
                        cut[c] && at(Node::In(to)) < at(Node::Out(from))
                    })
                    .collect();
                return (nodes, delayed);
            }
            Err(l) => {
                let c = loop_cut(connections, &cut, &l);
                cut[c] = true;
            }
        }
    }
}

/// The connection to cut on loop `l`: of its connections (an output followed by the input it
/// drives), the one into the instance that comes first, the first listed among equals. A
/// cycle has one: a node's dependency inside an instance is always input → output, so every
/// output on the cycle is followed by an input it drives through an uncut connection.
fn loop_cut(connections: &[(VarId, VarId)], cut: &[bool], l: &AlgebraicLoop) -> usize {
    let n = l.0.len();
    (0..n)
        .filter_map(|k| match (l.0[k], l.0[(k + 1) % n]) {
            (Node::Out(from), Node::In(to)) => {
                (0..connections.len()).find(|&c| !cut[c] && connections[c] == (from, to))
            }
            _ => None,
        })
        .min_by_key(|&c| (connections[c].1.instance, c))
        .expect("an algebraic loop holds a connection")
}

/// The Jacobi order: every output, then every input, each grouped by instance (in the
/// connections' order within an instance), whatever the dependencies.
fn jacobi(connections: &[(VarId, VarId)]) -> Vec<Node> {
    let (mut nodes, _) = nodes_of(connections);
    nodes.sort_by_key(|n| match *n {
        Node::Out(v) => (0, v.instance),
        Node::In(v) => (1, v.instance),
    });
    nodes
}

/// The orders of a plan: at run time, under its algorithm, and in Initialization Mode.
#[derive(Debug, Clone)]
pub struct Wiring {
    pub run: Vec<Node>,
    /// How many nodes of `run` come before the recorded variables are read: all of them for
    /// Gauss-Seidel (a row shows this communication point's exchange), the outputs for Jacobi.
    pub record_after: usize,
    /// Gauss-Seidel: the connections (indices into the plan's) that cut an algebraic loop,
    /// whose input gets the value of the previous communication point. Empty for Jacobi,
    /// where every connection works so.
    pub delayed: Vec<usize>,
    /// The initialization order: by InitialUnknowns when they form no loop, else the
    /// Gauss-Seidel order of the run-time dependencies.
    pub init: Vec<Node>,
    /// The loop among the InitialUnknowns dependencies, named, if there is one.
    pub init_loop: Option<String>,
}

impl Wiring {
    /// Order `plan`'s connections under its algorithm with the dependencies `models` declare.
    pub fn new(plan: &Plan, models: &[&ModelDescription]) -> Self {
        let pairs: Vec<(VarId, VarId)> = plan.connections.iter().map(|c| (c.from, c.to)).collect();
        let run_deps = |o: VarId, i: VarId| {
            models[o.instance]
                .output_dependencies(o.variable)
                .contains(&i.variable)
        };
        let (ordered, delayed) = gauss_seidel(&pairs, &run_deps);
        let init_deps =
            |o: VarId, i: VarId| initial_dependency(models[o.instance], o.variable, i.variable);
        let (init, init_loop) = match order(&pairs, &vec![false; pairs.len()], &init_deps) {
            Ok(init) => (init, None),
            Err(l) => (ordered.clone(), Some(name_loop(plan, models, &l))),
        };
        let (run, record_after, delayed) = match plan.algorithm {
            Algorithm::GaussSeidel => (ordered.clone(), ordered.len(), delayed),
            Algorithm::Jacobi => {
                let run = jacobi(&pairs);
                let outputs = run.iter().filter(|n| matches!(n, Node::Out(_))).count();
                (run, outputs, Vec::new())
            }
        };
        Self {
            run,
            record_after,
            delayed,
            init,
            init_loop,
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn v(instance: usize, variable: usize) -> VarId {
        VarId { instance, variable }
    }

    /// The output node of variable `variable` of instance `instance`.
    fn out(instance: usize, variable: usize) -> Node {
        Node::Out(v(instance, variable))
    }

    /// The input node of variable `variable` of instance `instance`.
    fn input(instance: usize, variable: usize) -> Node {
        Node::In(v(instance, variable))
    }

    /// [`order`] with no connection cut.
    fn uncut(
        conns: &[(VarId, VarId)],
        feeds: &dyn Fn(VarId, VarId) -> bool,
    ) -> Result<Vec<Node>, AlgebraicLoop> {
        order(conns, &vec![false; conns.len()], feeds)
    }

    /// Every node of `chain` comes before the next one in `order`.
    fn assert_in_order(order: &[Node], chain: &[Node]) {
        let pos = |n: &Node| order.iter().position(|m| m == n).unwrap();
        for pair in chain.windows(2) {
            assert!(pos(&pair[0]) < pos(&pair[1]), "{pair:?} in {order:?}");
        }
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
        let order = uncut(&conns, &plant_and_controller).unwrap();
        assert_eq!(order.len(), 4);
        assert_in_order(&order, &[out(0, 2), input(1, 11), out(1, 10), input(0, 1)]);
    }

    #[test]
    fn without_dependencies_the_connections_order_is_kept() {
        let conns = [(v(0, 1), v(1, 1)), (v(1, 2), v(0, 2))];
        let order = uncut(&conns, &|_, _| false).unwrap();
        assert_eq!(order, [out(0, 1), input(1, 1), out(1, 2), input(0, 2)]);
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
        let order = uncut(&conns, &|_, _| false).unwrap();
        assert_eq!(
            order,
            [
                out(1, 10),
                out(1, 11),
                input(0, 1),
                input(0, 2),
                out(0, 20),
                out(0, 21),
                input(1, 0),
                input(1, 1)
            ]
        );
        // With feedthrough the grouping gives way: the controller's output 10 depends on its
        // input 0, so it is read only after that input is written.
        let feeds = |o: VarId, i: VarId| o == v(1, 10) && i == v(1, 0);
        let order = uncut(&conns, &feeds).unwrap();
        assert_in_order(&order, &[out(0, 20), input(1, 0), out(1, 10), input(0, 1)]);
    }

    #[test]
    fn two_feedthrough_blocks_in_a_ring_are_a_loop_with_every_node() {
        let conns = [(v(0, 1), v(1, 0)), (v(1, 1), v(0, 0))];
        let l = uncut(&conns, &|o, i| o.variable == 1 && i.variable == 0).unwrap_err();
        assert_eq!(l.0.len(), 4, "{l:?}");
        for n in [out(0, 1), input(1, 0), out(1, 1), input(0, 0)] {
            assert!(l.0.contains(&n), "{n:?} missing from {l:?}");
        }
        // Each node depends on the one before it, starting at the first output.
        assert_eq!(l.0, [out(0, 1), input(1, 0), out(1, 1), input(0, 0)]);
    }

    #[test]
    fn a_loop_behind_an_acyclic_part_reports_only_the_cycle() {
        // 2.y -> 0.u starts a chain into the 0 <-> 1 ring; 2 is not on the loop.
        let conns = [(v(2, 1), v(0, 5)), (v(0, 1), v(1, 0)), (v(1, 1), v(0, 0))];
        let feeds = |o: VarId, i: VarId| o.variable == 1 && (i.variable == 0 || i.variable == 5);
        let l = uncut(&conns, &feeds).unwrap_err();
        assert!(l.0.iter().all(|n| n.var().instance != 2), "{l:?}");
        assert_eq!(l.0.len(), 4, "{l:?}");
    }

    /// Output 1 of every instance feeds through from its inputs 0 and 5.
    fn feeds_from_0_and_5(o: VarId, i: VarId) -> bool {
        o.variable == 1 && (i.variable == 0 || i.variable == 5)
    }

    #[test]
    fn gauss_seidel_cuts_a_ring_into_the_first_instance() {
        // Listed so that the connection into instance 0 comes second.
        let conns = [(v(0, 1), v(1, 0)), (v(1, 1), v(0, 0))];
        let (order, delayed) = gauss_seidel(&conns, &feeds_from_0_and_5);
        assert_eq!(delayed, [1], "the connection into instance 0 is cut");
        assert_eq!(
            order,
            [input(0, 0), out(0, 1), input(1, 0), out(1, 1)],
            "instance 0 steps on 1's previous output, 1 on 0's output of this point"
        );
    }

    #[test]
    fn gauss_seidel_cuts_every_loop_once_and_leaves_the_rest_in_dependency_order() {
        // Two rings that share instance 0 (0 <-> 1 and 0 <-> 2) and a chain 3 -> 0 into them.
        let conns = [
            (v(0, 1), v(1, 0)),
            (v(1, 1), v(0, 0)),
            (v(0, 1), v(2, 0)),
            (v(2, 1), v(0, 5)),
            (v(3, 1), v(0, 0)),
        ];
        // 3 -> 0.u and 1 -> 0.u drive the same input here only to give the chain a place;
        // the plan refuses that, the ordering does not care.
        let (order, delayed) = gauss_seidel(&conns, &feeds_from_0_and_5);
        assert_eq!(delayed, [1, 3], "both connections into instance 0");
        let at = |n: Node| order.iter().position(|&m| m == n).unwrap();
        for (c, &(from, to)) in conns.iter().enumerate() {
            let delayed_here = at(Node::In(to)) < at(Node::Out(from));
            assert_eq!(delayed_here, delayed.contains(&c), "connection {c}");
        }
        assert!(at(out(3, 1)) < at(input(0, 0)));
    }

    #[test]
    fn gauss_seidel_without_a_loop_is_the_dependency_order() {
        let conns = [(v(1, 1), v(0, 1)), (v(0, 2), v(1, 0))];
        let feeds = |o: VarId, i: VarId| o == v(1, 1) && i == v(1, 0);
        let (ordered, delayed) = gauss_seidel(&conns, &feeds);
        assert!(delayed.is_empty());
        assert_eq!(ordered, order(&conns, &[false, false], &feeds).unwrap());
    }

    #[test]
    fn jacobi_reads_every_output_before_it_writes_any_input() {
        let conns = [(v(1, 1), v(0, 0)), (v(0, 1), v(1, 0)), (v(1, 2), v(0, 5))];
        assert_eq!(
            jacobi(&conns),
            [
                out(0, 1),
                out(1, 1),
                out(1, 2),
                input(0, 0),
                input(0, 5),
                input(1, 0)
            ]
        );
    }
}
