//! The particle arrays: numpy 1-D arrays in, the core's [`ParticleInit`] out, and the
//! conversions between pairs of arrays and the core's `Vec2` lists.

use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArray2, PyArrayLike1};
use pyo3::prelude::*;
use sphwave_core::solver::mdbc::WallGeometry;
use sphwave_core::{Kind, ParticleInit, Vec2};

use crate::errors::invalid;

/// A float array-like of Python (a numpy array, a list, integers converted).
pub type Floats<'py> = PyArrayLike1<'py, f64, AllowTypeChange>;
/// An integer array-like of Python.
pub type Ints<'py> = PyArrayLike1<'py, i64, AllowTypeChange>;

/// The values of a float array-like.
pub fn vec_of(a: &Floats<'_>) -> Vec<f64> {
    a.as_array().iter().copied().collect()
}

/// Points (x, z) from two arrays of equal length.
pub fn pair_vec(a: &[f64], b: &[f64]) -> Vec<Vec2> {
    a.iter()
        .zip(b.iter())
        .map(|(&x, &z)| Vec2::new(x, z))
        .collect()
}

/// Points as an (N, 2) array [x, z].
pub fn vec2_array<'py>(py: Python<'py>, v: &[Vec2]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = v.iter().flat_map(|p| [p.x, p.y]).collect();
    Array2::from_shape_vec((v.len(), 2), flat)
        .expect("shape matches")
        .into_pyarray(py)
}

fn same_len(name: &str, len: usize, n: usize) -> PyResult<()> {
    if len != n {
        return Err(invalid(
            name,
            format!("has length {len} but x has length {n}: every particle array must have the same length"),
        ));
    }
    Ok(())
}

/// The caller's particles: arrays of one length (checked here, naming the array), kind codes
/// 0, 1, 2 and non-negative groups for moving particles (`None`: group 0 for all).
#[allow(clippy::too_many_arguments)]
pub fn particle_init(
    x: &Floats<'_>,
    z: &Floats<'_>,
    vx: &Floats<'_>,
    vz: &Floats<'_>,
    mass: &Floats<'_>,
    rho: &Floats<'_>,
    kind: &Ints<'_>,
    group: Option<&Ints<'_>>,
) -> PyResult<ParticleInit> {
    let n = x.as_array().len();
    for (name, len) in [
        ("z", z.as_array().len()),
        ("vx", vx.as_array().len()),
        ("vz", vz.as_array().len()),
        ("mass", mass.as_array().len()),
        ("rho", rho.as_array().len()),
        ("kind", kind.as_array().len()),
    ] {
        same_len(name, len, n)?;
    }
    let kinds = kind
        .as_array()
        .iter()
        .enumerate()
        .map(|(i, &k)| {
            u8::try_from(k).ok().and_then(Kind::from_code).ok_or_else(|| {
                invalid(
                    "kind",
                    format!("value {k} at index {i}: allowed are 0 (fluid), 1 (fixed boundary), 2 (moving boundary)"),
                )
            })
        })
        .collect::<PyResult<Vec<Kind>>>()?;
    let groups = match group {
        None => vec![0u32; n],
        Some(g) => {
            same_len("group", g.as_array().len(), n)?;
            g.as_array()
                .iter()
                .zip(kinds.iter())
                .enumerate()
                .map(|(i, (&v, &k))| {
                    if k != Kind::Moving {
                        Ok(0)
                    } else {
                        u32::try_from(v).map_err(|_| {
                            invalid("group", format!("value {v} at index {i} must be >= 0"))
                        })
                    }
                })
                .collect::<PyResult<Vec<u32>>>()?
        }
    };
    Ok(ParticleInit {
        pos: pair_vec(&vec_of(x), &vec_of(z)),
        vel: pair_vec(&vec_of(vx), &vec_of(vz)),
        mass: vec_of(mass),
        rho: vec_of(rho),
        kind: kinds,
        group: groups,
    })
}

/// The walls' geometry for mDBC: normals (normal_x, normal_z) and distances, all three or
/// none (the core checks lengths and values against the scheme).
pub fn wall_geometry(
    normal_x: Option<&Floats<'_>>,
    normal_z: Option<&Floats<'_>>,
    wall_distance: Option<&Floats<'_>>,
) -> PyResult<WallGeometry> {
    match (normal_x, normal_z, wall_distance) {
        (None, None, None) => Ok(WallGeometry::default()),
        (Some(nx), Some(nz), Some(d)) => {
            let (nx, nz) = (vec_of(nx), vec_of(nz));
            same_len("normal_z", nz.len(), nx.len())?;
            Ok(WallGeometry {
                normal: pair_vec(&nx, &nz),
                dist: vec_of(d),
            })
        }
        _ => Err(invalid(
            "normal_x",
            "normal_x, normal_z and wall_distance go together: give all three or none",
        )),
    }
}
