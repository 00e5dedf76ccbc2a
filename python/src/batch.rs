//! `Model.solve_batch`: many postures and loads at once, solved in Rust on
//! every core (rayon) with the GIL released; NumPy arrays in and out.

use numpy::{
    PyArray1, PyArray3, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use neckload::core::ids::Angle;
use neckload::core::models::{NeckModel, Request, RequestOptions};

use crate::request::{request, LoadsArg};

/// The per-row loads (the wrapper broadcasts scalars to length N; `None`:
/// the model's own for every row).
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub struct BatchLoads<'py> {
    pub gx: PyReadonlyArray1<'py, f64>,
    pub gy: PyReadonlyArray1<'py, f64>,
    pub gz: PyReadonlyArray1<'py, f64>,
    pub head_weight: Option<PyReadonlyArray1<'py, f64>>,
    pub helmet: Option<PyReadonlyArray1<'py, f64>>,
    pub helmet_com: Option<[f64; 3]>,
    pub segment_weights: bool,
}

/// The postures: N × 3 head angles, or N × k of the model's coordinates
/// (in `Model.coordinates`' order), degrees.
pub enum Postures {
    Angles(Vec<[f64; 3]>),
    Coordinates { names: Vec<String>, rows: Vec<f64> },
}

/// The postures of a batch: `angles` (N × 3) or `coordinates` (N × k).
///
/// Returns: them, or which to give.
pub fn postures(
    model: &dyn NeckModel,
    angles: Option<PyReadonlyArray2<'_, f64>>,
    coordinates: Option<PyReadonlyArray2<'_, f64>>,
) -> Result<Postures, String> {
    match (angles, coordinates) {
        (Some(a), None) => {
            let flat = rows_of(&a, 3, "angles")?;
            Ok(Postures::Angles(
                flat.chunks_exact(3).map(|r| [r[0], r[1], r[2]]).collect(),
            ))
        }
        (None, Some(c)) => {
            let names: Vec<String> = model.coordinates().into_iter().map(|c| c.name).collect();
            let rows = rows_of(&c, names.len(), "coordinates")?;
            Ok(Postures::Coordinates { names, rows })
        }
        _ => Err("give angles (N × 3: β, α, γ in degrees) or coordinates (N × k, the model's coordinates in degrees), one of them".into()),
    }
}

/// Rows of `a` (N × `k`) as a flat vector.
pub fn rows_of(a: &PyReadonlyArray2<'_, f64>, k: usize, what: &str) -> Result<Vec<f64>, String> {
    let shape = a.shape();
    if shape[1] != k {
        return Err(format!(
            "{what} has {} columns: give N × {k} (degrees)",
            shape[1]
        ));
    }
    Ok(a.as_array().iter().copied().collect())
}

/// Every row's request.
pub fn requests(
    model: &dyn NeckModel,
    postures: &Postures,
    loads: &BatchLoads<'_>,
    options: RequestOptions,
) -> Result<Vec<Request>, String> {
    let col = |a: &PyReadonlyArray1<'_, f64>| a.as_array().to_vec();
    let (gx, gy, gz) = (col(&loads.gx), col(&loads.gy), col(&loads.gz));
    let head = loads.head_weight.as_ref().map(col);
    let helmet = loads.helmet.as_ref().map(col);
    let n = gx.len();
    let rows = match postures {
        Postures::Angles(a) => a.len(),
        Postures::Coordinates { names, rows } => rows.len() / names.len().max(1),
    };
    if rows != n || [gy.len(), gz.len()].iter().any(|&l| l != n) {
        return Err(format!(
            "{rows} postures and {n} rows of loads: give one load (or one value for all) per posture"
        ));
    }
    let head_angles = model
        .coordinates()
        .iter()
        .map(|c| c.name.clone())
        .eq(Angle::ALL.iter().map(|a| a.name().to_string()));
    (0..n)
        .map(|i| {
            let (head_deg, coordinates_deg) = match postures {
                Postures::Angles(a) => (a[i], Vec::new()),
                Postures::Coordinates { names, rows } => {
                    let row = &rows[i * names.len()..(i + 1) * names.len()];
                    match head_angles {
                        true => ([row[0], row[1], row[2]], Vec::new()),
                        false => (
                            [0.0; 3],
                            names.iter().cloned().zip(row.iter().copied()).collect(),
                        ),
                    }
                }
            };
            let l = LoadsArg {
                gx: gx[i],
                gy: gy[i],
                gz: gz[i],
                head_weight: head.as_ref().map(|h| h[i]),
                helmet: helmet.as_ref().map(|h| h[i]),
                helmet_com: loads.helmet_com,
                segment_weights: loads.segment_weights,
            };
            Ok(request(head_deg, coordinates_deg, &l, options))
        })
        .collect()
}

/// What the batch computed: flat arrays, row by row.
struct Solved {
    muscle_force_n: Vec<f64>,
    muscle_capacity_n: Vec<f64>,
    /// Per row, `ModelSolution::capacity_factor` (NaN: none), if asked.
    capacity_factor: Option<Vec<f64>>,
    joint_load_n: Vec<f64>,
    status: Vec<i8>,
}

/// Runs `f` on rayon's global pool (`threads` none: every core) or on a
/// pool of `threads` threads.
///
/// Returns: what `f` returns, or why the pool could not start.
pub fn on_threads<T: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> T + Send,
) -> Result<T, String> {
    match threads {
        None => Ok(f()),
        Some(t) => rayon::ThreadPoolBuilder::new()
            .num_threads(t.max(1))
            .build()
            .map_err(|e| format!("cannot start {t} threads: {e}"))
            .map(|pool| pool.install(f)),
    }
}

/// Solves every row (on `threads` threads; none: every core).
///
/// Returns: the forces, or the first bad row's message ("row I: …").
fn solve_rows(
    model: &dyn NeckModel,
    rows: &[Request],
    threads: Option<usize>,
    capacity: bool,
) -> Result<Solved, String> {
    let solve = |r: &Request| {
        model.solve_keeping(r).map(|s| {
            let k = capacity.then(|| s.capacity_factor().unwrap_or(f64::NAN));
            (s.numbers(), s.is_ok(), k)
        })
    };
    let out = on_threads(threads, || -> Vec<_> {
        rows.par_iter().map(solve).collect()
    })?;
    let mut s = Solved {
        muscle_force_n: Vec::new(),
        muscle_capacity_n: Vec::new(),
        capacity_factor: capacity.then(Vec::new),
        joint_load_n: Vec::new(),
        status: Vec::with_capacity(out.len()),
    };
    for (i, r) in out.into_iter().enumerate() {
        let (numbers, ok, k) = r.map_err(|e| format!("row {i}: {e}"))?;
        if let (Some(all), Some(k)) = (s.capacity_factor.as_mut(), k) {
            all.push(k);
        }
        s.muscle_force_n.extend(numbers.muscle_force_n);
        s.muscle_capacity_n.extend(numbers.muscle_capacity_n);
        s.joint_load_n
            .extend(numbers.joint_load_n.iter().flatten().copied());
        s.status.push(i8::from(!ok));
    }
    Ok(s)
}

/// How a batch runs: on how many threads (none: every core), and whether
/// each row's capacity factor is computed (a linear programme per row).
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub struct BatchRun {
    pub threads: Option<usize>,
    pub capacity: bool,
}

/// `Model._solve_batch`: the arrays of every row, in a dict.
pub fn solve_batch<'py>(
    py: Python<'py>,
    model: &dyn NeckModel,
    postures: Postures,
    loads: BatchLoads<'py>,
    options: RequestOptions,
    run: BatchRun,
) -> Result<Bound<'py, PyDict>, PyErr> {
    let to_py = |e: String| pyo3::exceptions::PyValueError::new_err(e);
    let rows = requests(model, &postures, &loads, options).map_err(to_py)?;
    let n = rows.len();
    let solved = py
        .detach(|| solve_rows(model, &rows, run.threads, run.capacity))
        .map_err(to_py)?;
    let names = model.force_names();
    let (m, j) = (names.muscles.len(), names.joints.len());
    let d = PyDict::new(py);
    d.set_item("muscles", names.muscles)?;
    d.set_item("joints", names.joints)?;
    d.set_item(
        "muscle_force_n",
        PyArray1::from_vec(py, solved.muscle_force_n).reshape([n, m])?,
    )?;
    d.set_item(
        "muscle_capacity_n",
        PyArray1::from_vec(py, solved.muscle_capacity_n).reshape([n, m])?,
    )?;
    let loads: Bound<'py, PyArray3<f64>> =
        PyArray1::from_vec(py, solved.joint_load_n).reshape([n, j, 3])?;
    d.set_item("joint_load_n", loads)?;
    d.set_item("status", PyArray1::from_vec(py, solved.status))?;
    if let Some(k) = solved.capacity_factor {
        d.set_item("capacity_factor", PyArray1::from_vec(py, k))?;
    }
    Ok(d)
}
