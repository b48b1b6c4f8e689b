//! Writes the StateSpace variable table (`$OUT_DIR/variables.rs`): 474 variables whose names
//! (`A[i,j]`, ...) must be `&'static str` in a `const` table, which `const fn` cannot format.
//! The sizes below are the only copy of the limits; `src/variables.rs` re-exports them.

use std::fmt::Write;

const NX: usize = 12;
const NU: usize = 6;
const NY: usize = 12;

fn main() {
    let mut t = String::new();
    let _ = writeln!(t, "/// Largest number of states, inputs and outputs.");
    let _ = writeln!(t, "pub const MAX_X: usize = {NX};\npub const MAX_U: usize = {NU};\npub const MAX_Y: usize = {NY};");
    let inputs: Vec<String> = (1..=NU).map(|j| format!("\"u[{j}]\"")).collect();
    let _ = writeln!(t, "/// Every output y depends on every input (through D).\nconst ALL_INPUTS: &[&str] = &[{}];", inputs.join(", "));
    let _ = writeln!(t, "#[rustfmt::skip]\npub const VARIABLES: &[V] = &[");
    for j in 1..=NU {
        let _ = writeln!(t, "    V::input(\"u[{j}]\", 0.0).describe(\"Input {j}\"),");
    }
    for i in 1..=NY {
        let _ = writeln!(t, "    V::output(\"y[{i}]\", ALL_INPUTS).describe(\"Output {i}: row {i} of C x + D u (0 beyond ny)\"),");
    }
    for i in 1..=NX {
        let _ = writeln!(
            t,
            "    V::state(\"x[{i}]\").describe(\"State {i} (0 beyond nx)\"),"
        );
    }
    let _ = writeln!(
        t,
        "    V::parameter_integer(\"nx\", 1).range(0.0, {NX}.0).describe(\"Number of states, 0..{NX}\"),"
    );
    let _ = writeln!(
        t,
        "    V::parameter_integer(\"nu\", 1).range(0.0, {NU}.0).describe(\"Number of inputs, 0..{NU}\"),"
    );
    let _ = writeln!(
        t,
        "    V::parameter_integer(\"ny\", 1).range(0.0, {NY}.0).describe(\"Number of outputs, 0..{NY}\"),"
    );
    let _ = writeln!(t, "    V::parameter_integer(\"mode\", 1).one_of(&[1, 2]).describe(\"1 = continuous x' = Ax + Bu (exact ZOH over each communication step), 2 = discrete x[k+1] = A x[k] + B u[k] at t = k Ts\"),");
    let _ = writeln!(t, "    V::parameter(\"Ts\", 0.1).positive().unit(\"s\").describe(\"Sample time of the discrete mode; samples at the multiples of Ts\"),");
    for i in 1..=NX {
        let _ = writeln!(
            t,
            "    V::parameter(\"x0[{i}]\", 0.0).describe(\"Initial state {i}\"),"
        );
    }
    for (m, rows, cols) in [("A", NX, NX), ("B", NX, NU), ("C", NY, NX), ("D", NY, NU)] {
        for i in 1..=rows {
            for j in 1..=cols {
                let _ = writeln!(t, "    V::parameter(\"{m}[{i},{j}]\", 0.0),");
            }
        }
    }
    let _ = writeln!(t, "];");
    let out = std::path::Path::new(&std::env::var("OUT_DIR").unwrap()).join("variables.rs");
    std::fs::write(out, t).unwrap();
    println!("cargo:rerun-if-changed=build.rs");
}
