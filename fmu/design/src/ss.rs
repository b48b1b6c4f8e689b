//! A plain state-space container `x' = A x + B u, y = C x + D u` and the two interconnections
//! the PID loops of seed 002 need (series connection and feedback around one output).

use nalgebra::DMatrix;

/// Continuous or discrete LTI system; which one is up to the caller (the functions here are
/// algebraic and apply to both).
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    /// n×n.
    pub a: DMatrix<f64>,
    /// n×m.
    pub b: DMatrix<f64>,
    /// p×n.
    pub c: DMatrix<f64>,
    /// p×m.
    pub d: DMatrix<f64>,
}

impl StateSpace {
    /// Build and check dimensions.
    ///
    /// # Panics
    /// If the matrix sizes are inconsistent.
    pub fn new(a: DMatrix<f64>, b: DMatrix<f64>, c: DMatrix<f64>, d: DMatrix<f64>) -> Self {
        let n = a.nrows();
        assert_eq!(a.ncols(), n, "StateSpace: A must be square");
        assert_eq!(b.nrows(), n, "StateSpace: B rows");
        assert_eq!(c.ncols(), n, "StateSpace: C columns");
        assert_eq!(d.nrows(), c.nrows(), "StateSpace: D rows");
        assert_eq!(d.ncols(), b.ncols(), "StateSpace: D columns");
        StateSpace { a, b, c, d }
    }

    /// A static gain `y = k u` (no states).
    pub fn gain(k: f64) -> Self {
        StateSpace::new(
            DMatrix::zeros(0, 0),
            DMatrix::zeros(0, 1),
            DMatrix::zeros(1, 0),
            DMatrix::from_element(1, 1, k),
        )
    }

    /// Number of states.
    pub fn states(&self) -> usize {
        self.a.nrows()
    }

    /// Number of inputs.
    pub fn inputs(&self) -> usize {
        self.b.ncols()
    }

    /// Number of outputs.
    pub fn outputs(&self) -> usize {
        self.c.nrows()
    }

    /// Keep only the listed outputs (rows of `C` and `D`).
    pub fn select_outputs(&self, rows: &[usize]) -> Self {
        let c = DMatrix::from_fn(rows.len(), self.states(), |i, j| self.c[(rows[i], j)]);
        let d = DMatrix::from_fn(rows.len(), self.inputs(), |i, j| self.d[(rows[i], j)]);
        StateSpace::new(self.a.clone(), self.b.clone(), c, d)
    }

    /// Series connection `self → then`: the outputs of `self` drive the inputs of `then`.
    /// States are `[x_self; x_then]`.
    ///
    /// # Panics
    /// If `self.outputs() != then.inputs()`.
    pub fn series(&self, then: &StateSpace) -> StateSpace {
        assert_eq!(self.outputs(), then.inputs(), "series: size mismatch");
        let (n1, n2) = (self.states(), then.states());
        let mut a = DMatrix::<f64>::zeros(n1 + n2, n1 + n2);
        a.view_mut((0, 0), (n1, n1)).copy_from(&self.a);
        a.view_mut((n1, 0), (n2, n1))
            .copy_from(&(&then.b * &self.c));
        a.view_mut((n1, n1), (n2, n2)).copy_from(&then.a);
        let mut b = DMatrix::<f64>::zeros(n1 + n2, self.inputs());
        b.view_mut((0, 0), (n1, self.inputs())).copy_from(&self.b);
        b.view_mut((n1, 0), (n2, self.inputs()))
            .copy_from(&(&then.b * &self.d));
        let mut c = DMatrix::<f64>::zeros(then.outputs(), n1 + n2);
        c.view_mut((0, 0), (then.outputs(), n1))
            .copy_from(&(&then.d * &self.c));
        c.view_mut((0, n1), (then.outputs(), n2)).copy_from(&then.c);
        let d = &then.d * &self.d;
        StateSpace::new(a, b, c, d)
    }

    /// Close a unity negative-feedback loop: `controller` (1 input, 1 output) acts on the error
    /// `e = r − y_f` between the reference `r` and output `feedback_output` of `plant`
    /// (1 input); the result maps `r` to *all* plant outputs. States are `[x_plant; x_ctrl]`.
    /// A direct feedthrough on the fed-back output is allowed (the algebraic loop is solved);
    /// `None` if it is ill-posed (`1 + D_f D_c = 0`).
    ///
    /// # Panics
    /// If the controller or plant is not single-input/single-output on the connected ports.
    pub fn feedback(
        controller: &StateSpace,
        plant: &StateSpace,
        feedback_output: usize,
    ) -> Option<StateSpace> {
        assert_eq!(controller.inputs(), 1, "feedback: controller must be SISO");
        assert_eq!(controller.outputs(), 1, "feedback: controller must be SISO");
        assert_eq!(plant.inputs(), 1, "feedback: plant must have one input");
        assert!(
            feedback_output < plant.outputs(),
            "feedback: no such output"
        );
        let (np, nc) = (plant.states(), controller.states());
        let cf = plant.c.row(feedback_output).into_owned();
        let df = plant.d[(feedback_output, 0)];
        let dc = controller.d[(0, 0)];
        let denom = 1.0 + df * dc;
        if denom.abs() < 1e-12 {
            return None;
        }
        // e = er r + ex x + exc xc
        let er = 1.0 / denom;
        let ex = &cf * (-1.0 / denom);
        let exc = &controller.c * (-df / denom);
        // u = Dc e + Cc xc
        let ur = dc * er;
        let ux = &ex * dc;
        let uxc = &controller.c + &exc * dc;
        let mut a = DMatrix::<f64>::zeros(np + nc, np + nc);
        a.view_mut((0, 0), (np, np))
            .copy_from(&(&plant.a + &plant.b * &ux));
        a.view_mut((0, np), (np, nc)).copy_from(&(&plant.b * &uxc));
        a.view_mut((np, 0), (nc, np))
            .copy_from(&(&controller.b * &ex));
        a.view_mut((np, np), (nc, nc))
            .copy_from(&(&controller.a + &controller.b * &exc));
        let mut b = DMatrix::<f64>::zeros(np + nc, 1);
        b.view_mut((0, 0), (np, 1)).copy_from(&(&plant.b * ur));
        b.view_mut((np, 0), (nc, 1))
            .copy_from(&(&controller.b * er));
        let p = plant.outputs();
        let mut c = DMatrix::<f64>::zeros(p, np + nc);
        c.view_mut((0, 0), (p, np))
            .copy_from(&(&plant.c + &plant.d * &ux));
        c.view_mut((0, np), (p, nc)).copy_from(&(&plant.d * &uxc));
        let d = &plant.d * ur;
        Some(StateSpace::new(a, b, c, d))
    }
}
