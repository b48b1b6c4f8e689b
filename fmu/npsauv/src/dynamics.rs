//! The 6-DOF right-hand side of the NPS AUV II: ẋ = f(x, u).
//!
//! This is the one file that holds the plant's equations. The structure is
//! Boncal's DTNSRDC-2510 form (seed 000, Appendix A) in the notation of
//! Fossen's MSS `npsauv.m`: M ν̇ = τ_control + τ_hydrodynamic + τ_crossflow
//! + τ_hydrostatic, η̇ = J(η) ν, and first-order actuators.
//!
//! State (17): `u v w p q r` (BODY velocities, m/s and rad/s), `x y z`
//! (NED position, m), `φ θ ψ` (zyx Euler angles, rad), and the actuator
//! positions `δr δs δbp δbs` (rad) and propeller speed `n` (rpm).

use crate::scalar::{sign, Real};
use crate::vehicle::{invert6, Crossflow, RigidBodySigns, Vehicle};

/// Number of continuous states.
pub const N_STATES: usize = 17;

/// Index of each state in the state vector.
pub mod ix {
    pub const U: usize = 0;
    pub const V: usize = 1;
    pub const W: usize = 2;
    pub const P: usize = 3;
    pub const Q: usize = 4;
    pub const R: usize = 5;
    pub const X: usize = 6;
    pub const Y: usize = 7;
    pub const Z: usize = 8;
    pub const PHI: usize = 9;
    pub const THETA: usize = 10;
    pub const PSI: usize = 11;
    pub const DELTA_R: usize = 12;
    pub const DELTA_S: usize = 13;
    pub const DELTA_BP: usize = 14;
    pub const DELTA_BS: usize = 15;
    pub const N: usize = 16;
}

/// Actuator stops and lag.
#[derive(Clone, Debug, PartialEq)]
pub struct Actuators {
    /// Stops of δr, δs, δbp, δbs \[rad\] and of n \[rpm\].
    pub limits: [f64; 5],
    /// First-order lag time constant \[s\], the same for every actuator.
    pub time_constant: f64,
}

impl Default for Actuators {
    /// MSS: ±20° on every plane, ±1500 rpm, T = 0.1 s.
    fn default() -> Self {
        let d = 20f64.to_radians();
        Actuators {
            limits: [d, d, d, d, 1500.0],
            time_constant: 0.1,
        }
    }
}

/// Everything outside the vehicle that drives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs<S> {
    /// Commanded δr, δs, δbp, δbs \[rad\] and n \[rpm\].
    pub command: [S; 5],
    /// Horizontal current speed [m/s] and the direction it flows to [rad, NED].
    pub current_speed: S,
    pub current_direction: S,
    /// Vertical current [m/s, positive down].
    pub current_w: S,
    /// Added buoyancy δB \[N\]; positive makes the vehicle lighter.
    pub buoyancy_change: S,
}

impl<S: Real> Inputs<S> {
    /// Commands only: still water, neutral buoyancy.
    pub fn commands(command: [S; 5]) -> Self {
        Inputs {
            command,
            current_speed: S::cst(0.0),
            current_direction: S::cst(0.0),
            current_w: S::cst(0.0),
            buoyancy_change: S::cst(0.0),
        }
    }
}

/// A vehicle ready to evaluate: constants plus what is derived from them once (the inverted
/// mass matrix, the products of constants the equations use, the crossflow strips), so each
/// evaluation of the right-hand side does only the work that depends on the state. Build a new
/// `Plant` after changing `vehicle` or `actuators`.
#[derive(Clone, Debug)]
pub struct Plant {
    pub vehicle: Vehicle,
    pub actuators: Actuators,
    m_inv: [[f64; 6]; 6],
    k: Derived,
}

/// Products of vehicle constants, each computed as the equations write it (so the values are
/// bit for bit those the equations would compute inline).
#[derive(Clone, Debug)]
struct Derived {
    r2: f64,
    r3: f64,
    r4: f64,
    r5: f64,
    mass: f64,
    half_rho: f64,
    /// The thrust coefficient `0.008 L² / 2` and the inverse of the slipstream normalization
    /// `√(ct1 + 1) − 1 + ε`.
    ct1: f64,
    inv_eps_den: f64,
    /// 1 / the actuators' time constant.
    inv_time_constant: f64,
    r3_xqdsn: f64,
    r2_ydr: f64,
    r3_zqn: f64,
    r4_kpn: f64,
    r3_kprop: f64,
    r4_mqn: f64,
    r3_nprop: f64,
    r3_ndr: f64,
    m_xvr: f64,
    xwq_m: f64,
    m_xg_l_xqq: f64,
    m_xg_l_xrr: f64,
    m_yg_l: f64,
    xpr_m_zg_l: f64,
    z_mass: f64,
    m_iz_ix: f64,
    iy_iz: f64,
    ix_iy: f64,
    drag_y: f64,
    drag_z: f64,
    strips: Strips,
}

/// Room for the most crossflow strips a hull is cut into (MSS's 11), rounded up to pairs.
const MAX_STRIPS: usize = 12;

/// The crossflow strips, one array per quantity so that each pass over them is a loop over
/// plain arrays (which the compiler turns into packed square roots and divisions). Strip `i`
/// lies at `x[i]` with length `dx[i]`; `xm[i]` is the lever of the pitch term (`x` for MSS's
/// `(w + x q)`, `−x` for the consistent form). The first `n` are the hull's; the passes
/// without sums run over all [`MAX_STRIPS`] (a fixed count packs best), and the rest (all
/// zeros) are left out of the sums.
#[derive(Clone, Debug)]
struct Strips {
    n: usize,
    x: [f64; MAX_STRIPS],
    dx: [f64; MAX_STRIPS],
    x_dx: [f64; MAX_STRIPS],
    xm: [f64; MAX_STRIPS],
    xm_dx: [f64; MAX_STRIPS],
}

impl Strips {
    /// Strips at `x` of length `dx`, with the pitch lever's sign.
    fn new(strips: impl IntoIterator<Item = (f64, f64)>, pitch_sign: f64) -> Self {
        let mut s = Strips {
            n: 0,
            x: [0.0; MAX_STRIPS],
            dx: [0.0; MAX_STRIPS],
            x_dx: [0.0; MAX_STRIPS],
            xm: [0.0; MAX_STRIPS],
            xm_dx: [0.0; MAX_STRIPS],
        };
        for (i, (x, dx)) in strips.into_iter().enumerate() {
            s.x[i] = x;
            s.dx[i] = dx;
            s.x_dx[i] = x * dx;
            s.xm[i] = pitch_sign * x;
            s.xm_dx[i] = pitch_sign * x * dx;
            s.n = i + 1;
        }
        s
    }
}

impl Derived {
    fn new(veh: &Vehicle, actuators: &Actuators) -> Self {
        let c = &veh.hydro;
        let l = veh.length;
        let (r2, r3, r4, r5) = (veh.scale(2), veh.scale(3), veh.scale(4), veh.scale(5));
        let mass = veh.mass();
        let m = mass / r3; // nondimensional mass
        let [xg, yg, zg] = veh.r_g;
        let ct1 = 0.008 * l * l / 2.0;
        let (z_sign, m_sign) = match veh.rigid_body {
            RigidBodySigns::Mss => (1.0, -1.0),
            RigidBodySigns::Dtnsrdc => (-1.0, 1.0),
        };
        let strips = match veh.crossflow {
            Crossflow::Mss => {
                let dx = l / 10.0;
                Strips::new((0..=10).map(|k| (-l / 2.0 + k as f64 * dx, dx)), 1.0)
            }
            Crossflow::Gauss => {
                // 4-point Gauss–Legendre on [0, 1] (Boncal's G4, GK4).
                const NODES: [f64; 4] = [
                    0.069431844202974,
                    0.330009478207572,
                    0.669990521792428,
                    0.930568155797026,
                ];
                const WEIGHTS: [f64; 4] = [
                    0.173927422568727,
                    0.326072577431273,
                    0.326072577431273,
                    0.173927422568727,
                ];
                Strips::new(
                    NODES
                        .iter()
                        .zip(WEIGHTS)
                        .map(|(xi, wk)| ((xi - 0.5) * l, wk * l)),
                    -1.0,
                )
            }
        };
        Derived {
            r2,
            r3,
            r4,
            r5,
            mass,
            half_rho: 0.5 * veh.rho,
            ct1,
            inv_eps_den: 1.0 / ((ct1 + 1.0).sqrt() - 1.0 + EPS_PROP),
            inv_time_constant: 1.0 / actuators.time_constant,
            r3_xqdsn: r3 * c.xqdsn,
            r2_ydr: r2 * c.ydr,
            r3_zqn: r3 * c.zqn,
            r4_kpn: r4 * c.kpn,
            r3_kprop: r3 * c.kprop,
            r4_mqn: r4 * c.mqn,
            r3_nprop: r3 * c.nprop,
            r3_ndr: r3 * c.ndr,
            m_xvr: m + c.xvr,
            xwq_m: c.xwq - m,
            m_xg_l_xqq: m * xg / l + c.xqq,
            m_xg_l_xrr: m * xg / l + c.xrr,
            m_yg_l: m * yg / l,
            xpr_m_zg_l: c.xpr - m * zg / l,
            z_mass: z_sign * mass,
            m_iz_ix: m_sign * (veh.iz - veh.ix),
            iy_iz: veh.iy - veh.iz,
            ix_iy: veh.ix - veh.iy,
            drag_y: veh.cdy * veh.section_height,
            drag_z: veh.cdz * veh.section_breadth,
            strips,
        }
    }
}

/// Small numbers MSS adds to keep the propeller and crossflow terms finite
/// as u → 0 or the crossflow speed → 0; kept so results agree with MSS.
const EPS_PROP: f64 = 1e-10;
const EPS_DRAG: f64 = 1e-6;

impl Plant {
    /// Prepare a vehicle; fails if its mass matrix is singular.
    pub fn new(vehicle: Vehicle, actuators: Actuators) -> Result<Self, String> {
        let m_inv = invert6(&vehicle.mass_matrix())
            .ok_or_else(|| "the vehicle's mass matrix is singular".to_string())?;
        Ok(Plant {
            k: Derived::new(&vehicle, &actuators),
            vehicle,
            actuators,
            m_inv,
        })
    }

    /// ẋ = f(x, u) for the 17-state vector.
    pub fn derivatives<S: Real>(&self, x: &[S; N_STATES], inp: &Inputs<S>) -> [S; N_STATES] {
        self.rhs(x, inp)
    }

    /// ẋ = f(x, u) in `f64`, with AVX2 where the CPU has it.
    pub fn derivatives_f64(&self, x: &[f64; N_STATES], inp: &Inputs<f64>) -> [f64; N_STATES] {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { self.rhs_avx2(x, inp) };
        }
        self.rhs(x, inp)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn rhs_avx2(&self, x: &[f64; N_STATES], inp: &Inputs<f64>) -> [f64; N_STATES] {
        self.rhs(x, inp)
    }

    #[inline(always)]
    fn rhs<S: Real>(&self, x: &[S; N_STATES], inp: &Inputs<S>) -> [S; N_STATES] {
        let veh = &self.vehicle;
        let c = &veh.hydro;
        let k = &self.k;
        let (u, v, w) = (x[ix::U], x[ix::V], x[ix::W]);
        let (p, q, r) = (x[ix::P], x[ix::Q], x[ix::R]);
        let (phi, theta, psi) = (x[ix::PHI], x[ix::THETA], x[ix::PSI]);

        // Ocean current, flowing towards `current_direction`, seen in BODY. Without a
        // horizontal current (the usual case) its two trigonometric calls are skipped: the
        // components are zero either way (up to the sign of a zero).
        let (u_c, v_c) = if inp.current_speed.is_zero() {
            (S::cst(0.0), S::cst(0.0))
        } else {
            let beta = inp.current_direction - psi;
            (
                inp.current_speed * beta.cos(),
                inp.current_speed * beta.sin(),
            )
        };
        let w_c = inp.current_w;
        let (ur, vr, wr) = (u - u_c, v - v_c, w - w_c);

        // Actuators: first-order lag towards the saturated command; the
        // position used by the hydrodynamics is saturated too.
        let lim = &self.actuators.limits;
        let k_lag = self.k.inv_time_constant;
        let mut xdot = [S::cst(0.0); N_STATES];
        for k in 0..5 {
            let cmd = inp.command[k].saturate(lim[k]);
            xdot[ix::DELTA_R + k] = (cmd - x[ix::DELTA_R + k]) * k_lag;
        }
        let dr = x[ix::DELTA_R].saturate(lim[0]);
        let ds = x[ix::DELTA_S].saturate(lim[1]);
        let dbp = x[ix::DELTA_BP].saturate(lim[2]);
        let dbs = x[ix::DELTA_BS].saturate(lim[3]);
        let n = x[ix::N].saturate(lim[4]) * (2.0 * std::f64::consts::PI / 60.0);

        let (r2, r3, r4, r5) = (k.r2, k.r3, k.r4, k.r5);
        let mass = k.mass;
        let [xg, yg, zg] = veh.r_g;

        // Propulsion (MSS form): η = 0.012 n / u, thrust and slipstream ε(η).
        let eta = n * 0.012 / (u + EPS_PROP);
        let x_prop = (eta.abs() * eta - 1.0) * 0.00385;
        let ct = eta.abs() * eta * k.ct1;
        let eps = ((ct + 1.0).sqrt() - 1.0)
            * (sign(n.value()) / sign(u.value() + EPS_PROP))
            * k.inv_eps_den
            - 1.0;

        // Control forces and moments.
        let tau_x = (ur * r * dr * c.xrdr + (ds * c.xqds + dbp * c.xqdb2 + dbs * c.xqdb2) * ur * q)
            * r3
            + (ur * vr * dr * c.xvdr
                + (ds * c.xwds + dbs * c.xwdb2 + dbp * c.xwdb2) * ur * wr
                + (ds * ds * c.xdsds + dr * dr * c.xdrdr) * ur * ur)
                * r2
            + ur * q * ds * eps * k.r3_xqdsn
            + (ur * wr * ds * c.xwdsn + ur * ur * ds * ds * c.xdsdsn) * eps * r2
            + ur * ur * x_prop * r2;
        let tau_y = ur * ur * dr * k.r2_ydr;
        let tau_z = ur * ur * (ds * c.zds + dbs * c.zdb2 + dbp * c.zdb2) * r2
            + ur * q * eps * k.r3_zqn
            + (ur * wr * c.zwn + ur * ur * ds * c.zdsn) * eps * r2;
        let tau_k = ur * p * eps * k.r4_kpn
            + ur * ur * ur * k.r3_kprop
            + ur * ur * (dbp * c.kdb2 + dbs * c.kdb2) * r3;
        let tau_m = ur * q * eps * k.r4_mqn
            + (wr * ur * c.mwn + ur * ur * ds * c.mdsn) * eps * r3
            + ur * ur * (ds * c.mds + dbp * c.mdb2 + dbs * c.mdb2) * r3;
        let tau_n = ur * ur * k.r3_nprop + ur * ur * dr * k.r3_ndr;

        // Viscous crossflow: strip integral over the hull.
        let (cy, cz, cm, cn) = self.crossflow(vr, wr, q, r);
        let half_rho = k.half_rho;

        // Restoring forces, τ_hs = -g(η); buoyancy_change adds to B.
        let wgt = veh.weight;
        let b = inp.buoyancy_change + veh.buoyancy;
        let [xb, yb, zb] = veh.r_b;
        let (sphi, cphi) = (phi.sin(), phi.cos());
        let (sth, cth) = (theta.sin(), theta.cos());
        let w_b = -b + wgt;
        let g = [
            w_b * sth,
            -(w_b * cth * sphi),
            -(w_b * cth * cphi),
            -((-b * yb + wgt * yg) * cth * cphi) + (-b * zb + wgt * zg) * cth * sphi,
            (-b * zb + wgt * zg) * sth + (-b * xb + wgt * xg) * cth * cphi,
            -((-b * xb + wgt * xg) * cth * sphi) - (-b * yb + wgt * yg) * sth,
        ];

        // MSS `npsauv.m` (2024) flips two rigid-body terms with respect to the
        // DTNSRDC equations: the heave Coriolis bracket and (Iz - Ix)·p·r (`k.z_mass`,
        // `k.m_iz_ix` carry the signs of `veh.rigid_body`).
        let (ixy, iyz, ixz) = (veh.ixy, veh.iyz, veh.ixz);

        // Hydrodynamic and rigid-body Coriolis terms.
        let x_h = (vr * vr * c.xvv + wr * wr * c.xww) * r2
            + (vr * r * k.m_xvr + wr * q * k.xwq_m + vr * p * c.xvp) * r3
            + (q * q * k.m_xg_l_xqq + r * r * k.m_xg_l_xrr - p * q * k.m_yg_l
                + p * r * k.xpr_m_zg_l
                + p * p * c.xpp)
                * r4;
        let y_h = (ur * vr * c.yv + vr * wr * c.yvw) * r2
            + (ur * p * c.yp + ur * r * c.yr + vr * q * c.yvq + wr * p * c.ywp + wr * r * c.ywr)
                * r3
            + (p * q * c.ypq + q * r * c.yqr) * r4
            - (ur * r - wr * p + p * q * xg - (p * p + r * r) * yg + q * r * zg) * mass;
        let z_h = (wr * ur * c.zw + vr * vr * c.zvv) * r2
            + (ur * q * c.zq + vr * p * c.zvp + vr * r * c.zvr) * r3
            + (p * p * c.zpp + p * r * c.zpr + r * r * c.zrr) * r4
            + (vr * p - ur * q + p * r * xg + q * r * yg - (p * p + q * q) * zg) * k.z_mass;
        let k_h = (ur * vr * c.kv + vr * wr * c.kvw) * r3
            + (ur * p * c.kp + ur * r * c.kr + vr * q * c.kvq + wr * p * c.kwp + wr * r * c.kwr)
                * r4
            + (p * q * c.kpq + q * r * c.kqr) * r5
            + q * r * k.iy_iz
            - p * r * ixy
            - (r * r - q * q) * iyz
            + p * q * ixz
            - ((vr * p - ur * q) * yg - (ur * r - wr * p) * zg) * mass;
        let m_h = (ur * wr * c.muw + vr * vr * c.mvv) * r3
            + (ur * q * c.muq + vr * p * c.mvp + vr * r * c.mvr) * r4
            + (p * p * c.mpp + p * r * c.mpr + r * r * c.mrr) * r5
            + p * r * k.m_iz_ix
            + q * r * ixy
            - p * q * iyz
            - (p * p - r * r) * ixz
            + ((vr * p - ur * q) * xg - (wr * q - vr * r) * zg) * mass;
        let n_h = (ur * vr * c.nv + vr * wr * c.nvw) * r3
            + (ur * p * c.np + ur * r * c.nr + vr * q * c.nvq + wr * p * c.nwp + wr * r * c.nwr)
                * r4
            + (p * q * c.npq + q * r * c.nqr) * r5
            + p * q * k.ix_iy
            + (p * p - q * q) * ixy
            + p * r * iyz
            - q * r * ixz
            - ((ur * r - wr * p) * xg - (wr * q - vr * r) * yg) * mass;

        let tau = [
            tau_x + x_h - g[0],
            tau_y + y_h - cy * half_rho - g[1],
            tau_z + z_h - cz * half_rho - g[2],
            tau_k + k_h - g[3],
            tau_m + m_h - cm * half_rho - g[4],
            tau_n + n_h - cn * half_rho - g[5],
        ];

        // ν̇ = ν̇_c + M⁻¹ τ, with ν̇_c = (v_c r, -u_c r, 0, 0, 0, 0).
        for (xd, row) in xdot.iter_mut().zip(&self.m_inv) {
            *xd = tau[1..]
                .iter()
                .zip(&row[1..])
                .fold(tau[0] * row[0], |acc, (&t, &m)| acc + t * m);
        }
        xdot[ix::U] = xdot[ix::U] + v_c * r;
        xdot[ix::V] = xdot[ix::V] - u_c * r;

        // Kinematics η̇ = J(η) ν (zyx Euler angles), on the absolute velocity; tan θ and the
        // 1/cos θ of the Euler rates from the sine and cosine already at hand.
        let (spsi, cpsi) = (psi.sin(), psi.cos());
        let sec = S::cst(1.0) / cth;
        let tth = sth * sec;
        xdot[ix::X] = u * cpsi * cth
            + v * (cpsi * sth * sphi - spsi * cphi)
            + w * (spsi * sphi + cpsi * cphi * sth);
        xdot[ix::Y] = u * spsi * cth
            + v * (cphi * cpsi + sphi * sth * spsi)
            + w * (cphi * sth * spsi - cpsi * sphi);
        xdot[ix::Z] = -(u * sth) + v * cth * sphi + w * cphi * cth;
        let q_r = q * sphi + r * cphi;
        xdot[ix::PHI] = p + q_r * tth;
        xdot[ix::THETA] = q * cphi - r * sphi;
        xdot[ix::PSI] = q_r * sec;
        xdot
    }

    /// The crossflow integrals (Cy, Cz, Cm, Cn) such that the forces are
    /// -(ρ/2)·(0, Cy, Cz, 0, Cm, Cn), summed over the strips of `veh.crossflow`.
    #[inline(always)]
    fn crossflow<S: Real>(&self, v: S, w: S, q: S, r: S) -> (S, S, S, S) {
        let st = &self.k.strips;
        let n = st.n;
        let zero = S::cst(0.0);
        // The local velocities and drag of every strip first, in passes with no dependence
        // between strips (their square roots and divisions overlap), then the sums in strip
        // order: the same operations on the same values as one pass per strip.
        let mut vl = [zero; MAX_STRIPS];
        let mut wl = [zero; MAX_STRIPS];
        for i in 0..MAX_STRIPS {
            vl[i] = v + r * st.x[i];
            wl[i] = w - q * st.x[i];
        }
        let mut drag = [zero; MAX_STRIPS];
        for i in 0..MAX_STRIPS {
            let ucf = (vl[i] * vl[i] + wl[i] * wl[i]).sqrt() + EPS_DRAG;
            // One division per strip: drag / Ucf times each velocity component.
            drag[i] = (vl[i] * vl[i] * self.k.drag_y + wl[i] * wl[i] * self.k.drag_z) / ucf;
        }
        let (mut cy, mut cz, mut cm, mut cn) = (zero, zero, zero, zero);
        for i in 0..n {
            cy = cy + drag[i] * vl[i] * st.dx[i];
            cz = cz + drag[i] * wl[i] * st.dx[i];
            // MSS writes (w + x q) here; the consistent strip moment of the
            // heave force -(ρ/2)·drag·(w - x q)/Ucf about y is +x times it.
            let wm = w + q * st.xm[i];
            cm = cm + drag[i] * wm * st.xm_dx[i];
            cn = cn + drag[i] * vl[i] * st.x_dx[i];
        }
        (cy, cz, cm, cn)
    }
}
