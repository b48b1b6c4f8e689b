//! NPS AUV II data in SI units: the one place the vehicle's numbers live.
//!
//! Figures from Healey & Lienard (1993) as carried by Fossen's MSS `npsauv.m`
//! (see `shared/reference/npsauv2.md`). Hydrodynamic coefficients are
//! nondimensional in the prime system; [`Vehicle`] holds the dimensional
//! constants and the inverse mass matrix derived from them.

/// Nondimensional hydrodynamic coefficients (prime system, length L).
#[derive(Clone, Debug, PartialEq)]
#[rustfmt::skip]
pub struct Hydro {
    // Surge
    pub xpp: f64, pub xqq: f64, pub xrr: f64, pub xpr: f64, pub xudot: f64,
    pub xwq: f64, pub xvp: f64, pub xvr: f64, pub xqds: f64, pub xqdb2: f64,
    pub xrdr: f64, pub xvv: f64, pub xww: f64, pub xvdr: f64, pub xwds: f64,
    pub xwdb2: f64, pub xdsds: f64, pub xdrdr: f64, pub xqdsn: f64,
    pub xwdsn: f64, pub xdsdsn: f64,
    // Sway
    pub ypdot: f64, pub yrdot: f64, pub ypq: f64, pub yqr: f64, pub yvdot: f64,
    pub yp: f64, pub yr: f64, pub yvq: f64, pub ywp: f64, pub ywr: f64,
    pub yv: f64, pub yvw: f64, pub ydr: f64,
    // Heave
    pub zqdot: f64, pub zpp: f64, pub zpr: f64, pub zrr: f64, pub zwdot: f64,
    pub zq: f64, pub zvp: f64, pub zvr: f64, pub zw: f64, pub zvv: f64,
    pub zds: f64, pub zdb2: f64, pub zqn: f64, pub zwn: f64, pub zdsn: f64,
    // Roll
    pub kpdot: f64, pub krdot: f64, pub kpq: f64, pub kqr: f64, pub kvdot: f64,
    pub kp: f64, pub kr: f64, pub kvq: f64, pub kwp: f64, pub kwr: f64,
    pub kv: f64, pub kvw: f64, pub kdb2: f64, pub kpn: f64, pub kprop: f64,
    // Pitch
    pub mqdot: f64, pub mpp: f64, pub mpr: f64, pub mrr: f64, pub mwdot: f64,
    pub muq: f64, pub mvp: f64, pub mvr: f64, pub muw: f64, pub mvv: f64,
    pub mds: f64, pub mdb2: f64, pub mqn: f64, pub mwn: f64, pub mdsn: f64,
    // Yaw
    pub npdot: f64, pub nrdot: f64, pub npq: f64, pub nqr: f64, pub nvdot: f64,
    pub np: f64, pub nr: f64, pub nvq: f64, pub nwp: f64, pub nwr: f64,
    pub nv: f64, pub nvw: f64, pub ndr: f64, pub nprop: f64,
}

/// Healey & Lienard's NPS AUV II coefficients (seed 002 misprints Muq; this is -6.8e-2).
#[rustfmt::skip]
pub const NPS_AUV_II: Hydro = Hydro {
    xpp: 7.0e-3, xqq: -1.5e-2, xrr: 4.0e-3, xpr: 7.5e-4, xudot: -7.6e-3,
    xwq: -2.0e-1, xvp: -3.0e-3, xvr: 2.0e-2, xqds: 2.5e-2, xqdb2: -1.3e-3,
    xrdr: -1.0e-3, xvv: 5.3e-2, xww: 1.7e-1, xvdr: 1.7e-3, xwds: 4.6e-2,
    xwdb2: 0.5e-2, xdsds: -1.0e-2, xdrdr: -1.0e-2, xqdsn: 2.0e-3,
    xwdsn: 3.5e-3, xdsdsn: -1.6e-3,

    ypdot: 1.2e-4, yrdot: 1.2e-3, ypq: 4.0e-3, yqr: -6.5e-3, yvdot: -5.5e-2,
    yp: 3.0e-3, yr: 3.0e-2, yvq: 2.4e-2, ywp: 2.3e-1, ywr: -1.9e-2,
    yv: -1.0e-1, yvw: 6.8e-2, ydr: 2.7e-2,

    zqdot: -6.8e-3, zpp: 1.3e-4, zpr: 6.7e-3, zrr: -7.4e-3, zwdot: -2.4e-1,
    zq: -1.4e-1, zvp: -4.8e-2, zvr: 4.5e-2, zw: -3.0e-1, zvv: -6.8e-2,
    zds: -7.3e-2, zdb2: -1.3e-2, zqn: -2.9e-3, zwn: -5.1e-3, zdsn: -1.0e-2,

    kpdot: -1.0e-3, krdot: -3.4e-5, kpq: -6.9e-5, kqr: 1.7e-2, kvdot: 1.2e-4,
    kp: -1.1e-2, kr: -8.4e-4, kvq: -5.1e-3, kwp: -1.3e-4, kwr: 1.4e-2,
    kv: 3.1e-3, kvw: -1.9e-1, kdb2: 0.0, kpn: -5.7e-4, kprop: 0.0,

    mqdot: -1.7e-2, mpp: 5.3e-5, mpr: 5.0e-3, mrr: 2.9e-3, mwdot: -6.8e-3,
    muq: -6.8e-2, mvp: 1.2e-3, mvr: 1.7e-2, muw: 1.0e-1, mvv: -2.6e-2,
    mds: -4.1e-2, mdb2: 3.5e-3, mqn: -1.6e-3, mwn: -2.9e-3, mdsn: -5.2e-3,

    npdot: -3.4e-5, nrdot: -3.4e-3, npq: -2.1e-2, nqr: 2.7e-3, nvdot: 1.2e-3,
    np: -8.4e-4, nr: -1.6e-2, nvq: -1.0e-2, nwp: -1.7e-2, nwr: 7.4e-3,
    nv: -7.4e-3, nvw: -2.7e-2, ndr: -1.3e-2, nprop: 0.0,
};

/// How the viscous crossflow strip integral is evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Crossflow {
    /// MSS `npsauv.m`: 11-point rectangle rule over [-L/2, L/2], constant
    /// section b = h = 0.53 m, and MSS's `(w + x q)` in the pitch term.
    /// Reproduces MSS to round-off; the default.
    Mss,
    /// Boncal (seed 000, Appendix A): 4-point Gauss–Legendre over the hull
    /// length with the pitch term in the physically consistent `(w - x q)`.
    /// The section is MSS's 0.53 m square: Boncal's breadth table is only
    /// partly legible and belongs to the SDV hull, not NPS AUV II.
    Gauss,
}

/// Signs of two rigid-body terms on which the public sources disagree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RigidBodySigns {
    /// As MSS `npsauv.m` (2024) writes them: `+m(v p - u q + ...)` in heave
    /// and `-(Iz - Ix) p r` in pitch. The default, so results match MSS.
    Mss,
    /// As the DTNSRDC-2510 equations (seed 000, Appendix A) and the 1994 MSS
    /// version have them: `-m(v p - u q + ...)` and `+(Iz - Ix) p r`.
    Dtnsrdc,
}

/// Dimensional vehicle constants (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct Vehicle {
    /// Length \[m\].
    pub length: f64,
    /// Weight \[N\].
    pub weight: f64,
    /// Buoyancy \[N\] (neutral: equal to the weight).
    pub buoyancy: f64,
    /// Gravity [m/s²].
    pub g: f64,
    /// Water density [kg/m³].
    pub rho: f64,
    /// Centre of gravity in BODY axes \[m\].
    pub r_g: [f64; 3],
    /// Centre of buoyancy in BODY axes \[m\].
    pub r_b: [f64; 3],
    /// Moments of inertia [kg m²].
    pub ix: f64,
    pub iy: f64,
    pub iz: f64,
    /// Products of inertia [kg m²].
    pub ixy: f64,
    pub iyz: f64,
    pub ixz: f64,
    /// Crossflow drag coefficients (sway, heave).
    pub cdy: f64,
    pub cdz: f64,
    /// Section height and breadth used by the strip integral \[m\].
    pub section_height: f64,
    pub section_breadth: f64,
    pub crossflow: Crossflow,
    pub rigid_body: RigidBodySigns,
    pub hydro: Hydro,
}

impl Vehicle {
    /// NPS AUV II with the MSS figures (ρ = 1025 kg/m³, MSS crossflow).
    pub fn nps_auv_ii() -> Self {
        Vehicle {
            length: 5.3,
            weight: 53400.0,
            buoyancy: 53400.0,
            g: 9.81,
            rho: 1025.0,
            r_g: [0.0, 0.0, 0.061],
            r_b: [0.0, 0.0, 0.0],
            ix: 2038.0,
            iy: 13587.0,
            iz: 13587.0,
            ixy: -13.58,
            iyz: -13.58,
            ixz: -13.58,
            cdy: 0.5,
            cdz: 0.6,
            section_height: 0.53,
            section_breadth: 0.53,
            crossflow: Crossflow::Mss,
            rigid_body: RigidBodySigns::Mss,
            hydro: NPS_AUV_II,
        }
    }

    /// Mass \[kg\] = W / g.
    pub fn mass(&self) -> f64 {
        self.weight / self.g
    }

    /// Prime-system scale ½ρLᵏ.
    pub fn scale(&self, k: i32) -> f64 {
        0.5 * self.rho * self.length.powi(k)
    }

    /// The 6×6 mass matrix M = M_RB + M_A (rigid body plus added mass).
    pub fn mass_matrix(&self) -> [[f64; 6]; 6] {
        let m = self.mass();
        let [xg, yg, zg] = self.r_g;
        let h = &self.hydro;
        let l = self.length;
        // M_RB = [[m I, -m S(r_g)], [m S(r_g), I_g]], S the skew matrix.
        let s = [[0.0, -zg, yg], [zg, 0.0, -xg], [-yg, xg, 0.0]];
        let ig = [
            [self.ix, -self.ixy, -self.ixz],
            [-self.ixy, self.iy, -self.iyz],
            [-self.ixz, -self.iyz, self.iz],
        ];
        let mut mm = [[0.0; 6]; 6];
        for i in 0..3 {
            mm[i][i] = m;
            for j in 0..3 {
                mm[i][3 + j] = -m * s[i][j];
                mm[3 + i][j] = m * s[i][j];
                mm[3 + i][3 + j] = ig[i][j];
            }
        }
        // M_A = -½ρL³ T⁻¹ A T⁻¹, T⁻¹ = diag(1, 1, 1, L, L, L).
        #[rustfmt::skip]
        let a = [
            [h.xudot, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, h.yvdot, 0.0, h.ypdot, 0.0, h.yrdot],
            [0.0, 0.0, h.zwdot, 0.0, h.zqdot, 0.0],
            [0.0, h.kvdot, 0.0, h.kpdot, 0.0, h.krdot],
            [0.0, 0.0, h.mwdot, 0.0, h.mqdot, 0.0],
            [0.0, h.nvdot, 0.0, h.npdot, 0.0, h.nrdot],
        ];
        let t = [1.0, 1.0, 1.0, l, l, l];
        let r3 = self.scale(3);
        for i in 0..6 {
            for j in 0..6 {
                mm[i][j] -= r3 * t[i] * a[i][j] * t[j];
            }
        }
        mm
    }
}

/// Inverse of a 6×6 matrix by Gauss–Jordan elimination with partial pivoting.
///
/// Returns `None` when the matrix is singular to working precision.
pub fn invert6(a: &[[f64; 6]; 6]) -> Option<[[f64; 6]; 6]> {
    let mut m = *a;
    let mut inv = [[0.0; 6]; 6];
    for (i, row) in inv.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for col in 0..6 {
        let pivot = (col..6).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[pivot][col].abs() < 1e-300 {
            return None;
        }
        m.swap(col, pivot);
        inv.swap(col, pivot);
        let p = m[col][col];
        for j in 0..6 {
            m[col][j] /= p;
            inv[col][j] /= p;
        }
        for i in 0..6 {
            if i != col {
                let f = m[i][col];
                if f != 0.0 {
                    for j in 0..6 {
                        m[i][j] -= f * m[col][j];
                        inv[i][j] -= f * inv[col][j];
                    }
                }
            }
        }
    }
    Some(inv)
}
