//! # kinc for Python
//!
//! The `kinc` Python module: load a robot file, pick a chain, and compute its forward
//! kinematics, Jacobian and every inverse-kinematics solution with numpy arrays. IK runs kinc's
//! plans through a compiled executor (`kinc::ik::exec`), with no code generated at run time;
//! the batch forms release the GIL and spread the poses over threads.
//!
//! ```python
//! import kinc, numpy as np
//! robot = kinc.load("robots/ur5e.yaml")
//! chain = robot.chain()                       # or robot.chain("base_link", "tool0")
//! pose = chain.fk([0.1, -1.2, 1.4, -0.3, 1.57, 0.2])
//! solutions = chain.ik(pose, nearest=np.zeros(6))
//! solutions.q, solutions.singular             # (k, 6) float64, (k,) bool
//! ```
//!
//! Every call into the kinc library is in [`engine`]; input checking in [`arrays`]; threads in
//! [`parallel`].

mod arrays;
mod engine;
mod parallel;

use engine::{IkScratch, Matrix4};
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::{
    PyFileNotFoundError, PyIndexError, PyOSError, PyPermissionError, PyUserWarning, PyValueError,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PySlice};

pyo3::create_exception!(
    kinc,
    RobotFileError,
    PyValueError,
    "A robot file with errors. `str(e)` and `e.text` are the rustc-style report (each error \
     with its `--> file:line:column` and the source line); `e.diagnostics` is a list of dicts \
     with keys `severity`, `code`, `message`, `file`, `line`, `column` and `hint` (`line`, \
     `column` and `hint` may be None)."
);

pyo3::create_exception!(
    kinc,
    RobotFileWarning,
    PyUserWarning,
    "A robot file that loaded with warnings (the rendered report is the message; \
     `Robot.warnings` lists them)."
);

/// Poses per chunk of an IK batch (a thread takes one chunk at a time).
const IK_CHUNK: usize = 64;
/// Configurations per chunk of an FK batch.
const FK_CHUNK: usize = 1024;

fn diagnostics_list<'py>(
    py: Python<'py>,
    diagnostics: &[engine::Diagnostic],
) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for d in diagnostics {
        let dict = PyDict::new(py);
        dict.set_item("severity", d.severity)?;
        dict.set_item("code", d.code)?;
        dict.set_item("message", &d.message)?;
        dict.set_item("file", &d.file)?;
        dict.set_item("line", d.line)?;
        dict.set_item("column", d.column)?;
        dict.set_item("hint", &d.hint)?;
        list.append(dict)?;
    }
    Ok(list)
}

fn file_error(py: Python<'_>, report: &engine::Report) -> PyErr {
    let error = RobotFileError::new_err(report.text.trim_end().to_string());
    let value = error.value(py);
    let attached = value.setattr("text", &report.text).and_then(|()| {
        let list = diagnostics_list(py, &report.diagnostics)?;
        value.setattr("diagnostics", list)
    });
    match attached {
        Ok(()) => error,
        Err(e) => e,
    }
}

fn robot(py: Python<'_>, loaded: Result<engine::Robot, engine::Report>) -> PyResult<Robot> {
    let robot = loaded.map_err(|report| file_error(py, &report))?;
    if !robot.warnings.diagnostics.is_empty() {
        let category = py.get_type::<RobotFileWarning>();
        py.import("warnings")?
            .call_method1("warn", (robot.warnings.text.trim_end(), category, 2))?;
    }
    Ok(Robot { inner: robot })
}

/// Loads a robot file (URDF, or kinc YAML in tree or DH form, by its extension). A file with
/// errors raises `RobotFileError` with the located diagnostics; one with warnings loads and
/// issues a `RobotFileWarning`; an unreadable one raises `OSError`.
#[pyfunction]
fn load(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Robot> {
    let loaded = engine::load_file(&path).map_err(|e| {
        let message = format!("cannot read {}: {e}", path.display());
        match e.kind() {
            std::io::ErrorKind::NotFound => PyFileNotFoundError::new_err(message),
            std::io::ErrorKind::PermissionDenied => PyPermissionError::new_err(message),
            _ => PyOSError::new_err(message),
        }
    })?;
    robot(py, loaded)
}

/// Loads a robot description from text. `name` names it in diagnostics and picks the format by
/// its extension (`"arm.urdf"`, `"arm.yaml"`; anything else is sniffed).
#[pyfunction]
#[pyo3(signature = (text, name = "<string>"))]
fn loads(py: Python<'_>, text: &str, name: &str) -> PyResult<Robot> {
    robot(py, engine::load_text(text, name))
}

/// A loaded, validated robot. `robot.chain()` is its default chain (the file's `chain`, or the
/// root to the only leaf); `robot.chain(base, tip)` any other.
#[pyclass(frozen, module = "kinc")]
struct Robot {
    inner: engine::Robot,
}

#[pymethods]
impl Robot {
    /// The robot's name.
    #[getter]
    fn name(&self) -> &str {
        self.inner.name()
    }

    /// The warnings the file loaded with, as dicts like `RobotFileError.diagnostics`.
    #[getter]
    fn warnings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        diagnostics_list(py, &self.inner.warnings.diagnostics)
    }

    /// The chain from link or frame `base` to `tip`, or the default chain when neither is
    /// given. Raises `ValueError` for an unknown name (with a "did you mean") or when the
    /// robot has no default chain.
    #[pyo3(signature = (base = None, tip = None))]
    fn chain(&self, base: Option<&str>, tip: Option<&str>) -> PyResult<Chain> {
        let ends = match (base, tip) {
            (Some(b), Some(t)) => Some((b, t)),
            (None, None) => None,
            _ => {
                return Err(PyValueError::new_err(
                    "give both base and tip, or neither for the default chain",
                ));
            }
        };
        let kinematics = self.inner.chain(ends).map_err(PyValueError::new_err)?;
        Ok(Chain { k: kinematics })
    }

    fn __repr__(&self) -> String {
        format!("<kinc.Robot {:?}>", self.inner.name())
    }
}

/// A serial chain of a robot: its joints and limits, forward kinematics, Jacobian and inverse
/// kinematics. Joint values are radians (revolute) and metres (prismatic); poses are 4×4
/// homogeneous matrices of the tip in the base frame.
#[pyclass(frozen, module = "kinc")]
struct Chain {
    k: engine::Kinematics,
}

/// The per-pose options of an IK call, checked: seeds (`n` values per pose, or none) and free
/// joint values (one per pose).
struct IkOptions {
    seeds: Option<Vec<f64>>,
    free: Vec<f64>,
}

impl Chain {
    fn label(&self) -> String {
        format!("{}:{}", self.k.info.base, self.k.info.tip)
    }

    /// A joint vector `q` of shape (n,), checked.
    fn configuration(&self, q: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
        Ok(arrays::real(q, "q")?
            .expect("q", &[Some(self.k.dof())])?
            .data)
    }

    fn check_ik(&self) -> PyResult<()> {
        match self.k.ik_unavailable() {
            Some(reason) => Err(pyo3::exceptions::PyNotImplementedError::new_err(format!(
                "chain {} has no IK: {reason}",
                self.label()
            ))),
            None => Ok(()),
        }
    }

    /// `nearest` (shape (n,), or (m, n) in a batch of `m`) and `free` (a number, or shape (m,)
    /// in a batch), checked against the chain: a free-joint chain needs `free`, or takes it
    /// from the seed; other chains take no `free`.
    fn options(
        &self,
        count: usize,
        batch: bool,
        nearest: Option<&Bound<'_, PyAny>>,
        free: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<IkOptions> {
        let n = self.k.dof();
        let seeds = match nearest {
            None => None,
            Some(obj) => {
                let seeds = arrays::real(obj, "nearest")?;
                Some(if batch && seeds.shape.len() == 2 {
                    seeds.expect("nearest", &[Some(count), Some(n)])?.data
                } else {
                    let one = seeds.expect("nearest", &[Some(n)])?.data;
                    one.repeat(count)
                })
            }
        };
        let free = match (self.k.info.free_joint, free) {
            (None, None) => vec![0.0; count],
            (None, Some(_)) => {
                return Err(PyValueError::new_err(format!(
                    "chain {} has no free joint (its IK class {} solves every joint): do not \
                     give free",
                    self.label(),
                    self.k.info.ik_class
                )));
            }
            (Some(_), Some(obj)) => {
                if let Ok(x) = obj.extract::<f64>() {
                    if !x.is_finite() {
                        return Err(PyValueError::new_err(format!(
                            "free is {x}: it must be finite"
                        )));
                    }
                    vec![x; count]
                } else if batch {
                    arrays::real(obj, "free")?
                        .expect("free", &[Some(count)])?
                        .data
                } else {
                    return Err(pyo3::exceptions::PyTypeError::new_err(
                        "free must be a number (the free joint's value)",
                    ));
                }
            }
            (Some(f), None) => match &seeds {
                Some(s) => s.iter().skip(f).step_by(n).copied().collect(),
                None => {
                    return Err(PyValueError::new_err(format!(
                        "chain {} has a free joint, `{}` (IK class {}): give its value with \
                         free=..., or a nearest= seed to take it from",
                        self.label(),
                        self.k.info.joint_names.get(f).map_or("?", String::as_str),
                        self.k.info.ik_class
                    )));
                }
            },
        };
        Ok(IkOptions { seeds, free })
    }
}

/// One pose's IK: the solutions' joint values and singular flags appended to `q` and
/// `singular`.
fn solve_into(
    k: &engine::Kinematics,
    target: &Matrix4,
    free: f64,
    seed: Option<&[f64]>,
    scratch: &mut IkScratch,
    q: &mut Vec<f64>,
    singular: &mut Vec<bool>,
) {
    k.ik(target, free, seed, scratch, &mut |values, flag| {
        q.extend_from_slice(values);
        singular.push(flag);
    });
}

fn threads_or_default(threads: Option<usize>) -> PyResult<usize> {
    match threads {
        Some(0) => Err(PyValueError::new_err("threads must be at least 1")),
        Some(t) => Ok(t),
        None => Ok(parallel::default_threads()),
    }
}

fn matrix<'py>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    data: Vec<f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let array = Array2::from_shape_vec((rows, cols), data)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(array.into_pyarray(py))
}

#[pymethods]
impl Chain {
    /// The base link or frame.
    #[getter]
    fn base(&self) -> &str {
        &self.k.info.base
    }

    /// The tip link or frame.
    #[getter]
    fn tip(&self) -> &str {
        &self.k.info.tip
    }

    /// Number of joint variables.
    #[getter]
    fn dof(&self) -> usize {
        self.k.dof()
    }

    /// The joint variables' names, in order.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.k.info.joint_names.clone()
    }

    /// Lower joint limits, shape (n,) (`-inf` for a continuous joint).
    #[getter]
    fn lower<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.k.info.lower.clone().into_pyarray(py)
    }

    /// Upper joint limits, shape (n,) (`inf` for a continuous joint).
    #[getter]
    fn upper<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.k.info.upper.clone().into_pyarray(py)
    }

    /// The IK class (`spherical-wrist/parallel-elbow`, `three-parallel`, `free-joint/…`,
    /// `planar-RR`, …) or `numeric`.
    #[getter]
    fn ik_class(&self) -> &str {
        &self.k.info.ik_class
    }

    /// `closed-form` or `numeric`.
    #[getter]
    fn ik_method(&self) -> &str {
        &self.k.info.ik_method
    }

    /// Why the chain is solved numerically (None for closed-form and search classes).
    #[getter]
    fn ik_reason(&self) -> Option<&str> {
        self.k.info.ik_reason.as_deref()
    }

    /// The joint whose value the caller gives to `ik` (`free=`) for free-joint classes
    /// (7-DOF arms), or None.
    #[getter]
    fn free_joint(&self) -> Option<&str> {
        let f = self.k.info.free_joint?;
        self.k.info.joint_names.get(f).map(String::as_str)
    }

    /// The tip pose at joint values `q` (shape (n,)): a (4, 4) float64 array.
    fn fk<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.configuration(q)?;
        let m = self.k.fk(&q);
        matrix(py, 4, 4, m.iter().flatten().copied().collect())
    }

    /// The geometric Jacobian at `q`: a (6, n) array, linear velocity rows over angular
    /// velocity rows, in the base frame, with the tip origin as reference point
    /// (`[v; ω] = J · q̇`).
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.configuration(q)?;
        let n = self.k.dof();
        let mut columns = vec![[0.0; 6]; n];
        self.k.jacobian(&q, &mut columns);
        let data = (0..6)
            .flat_map(|r| columns.iter().map(move |c| c[r]))
            .collect();
        matrix(py, 6, n, data)
    }

    /// Every IK solution for the tip pose `pose` (a (4, 4) rigid transform), within the joint
    /// limits, without repeats, as a `Solutions` (`.q` of shape (k, n), `.singular` of shape
    /// (k,); k = 0 when the pose is out of reach).
    ///
    /// `nearest=q0` moves each solution to its `θ + 2πk` variant nearest `q0` and orders them
    /// nearest first. `free=` is the free joint's value for free-joint classes (taken from
    /// `nearest` when not given; required otherwise).
    #[pyo3(signature = (pose, *, nearest = None, free = None))]
    fn ik(
        &self,
        py: Python<'_>,
        pose: &Bound<'_, PyAny>,
        nearest: Option<&Bound<'_, PyAny>>,
        free: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Solutions> {
        self.check_ik()?;
        let values = arrays::real(pose, "pose")?.expect("pose", &[Some(4), Some(4)])?;
        let target = arrays::pose(&values.data, || "pose".to_string())?;
        let options = self.options(1, false, nearest, free)?;
        let (mut q, mut singular) = (Vec::new(), Vec::new());
        solve_into(
            &self.k,
            &target,
            options.free.first().copied().unwrap_or(0.0),
            options.seeds.as_deref(),
            &mut IkScratch::default(),
            &mut q,
            &mut singular,
        );
        Solutions::new(py, self.k.dof(), q, singular)
    }

    /// Forward kinematics of many configurations `q` (shape (m, n)): an (m, 4, 4) array.
    /// Runs without the GIL, over `threads` threads (default: every core).
    #[pyo3(signature = (q, *, threads = None))]
    fn fk_batch<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, numpy::PyArray3<f64>>> {
        let n = self.k.dof();
        let q = arrays::real(q, "q")?.expect("q", &[None, Some(n)])?;
        let m = q.shape[0];
        let threads = threads_or_default(threads)?;
        let k = &self.k;
        let data = &q.data;
        let chunks = py.detach(|| {
            parallel::map_chunks(m, FK_CHUNK, threads, |range| {
                let mut out = Vec::with_capacity(16 * range.len());
                for i in range {
                    let config = data.get(i * n..(i + 1) * n).unwrap_or(&[]);
                    out.extend(k.fk(config).iter().flatten());
                }
                out
            })
        });
        let array = Array3::from_shape_vec((m, 4, 4), chunks.concat())
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(array.into_pyarray(py))
    }

    /// IK of many poses (shape (m, 4, 4)): every solution of every pose, as a
    /// `BatchSolutions` (`.q` of shape (total, n), `.singular` (total,), `.offsets` (m + 1,):
    /// pose i's solutions are rows `offsets[i]:offsets[i+1]`, also `batch[i]`).
    ///
    /// `nearest` is one seed (n,) for all poses or one per pose (m, n); `free` one value or
    /// one per pose (m,). Runs without the GIL, over `threads` threads (default: every core).
    #[pyo3(signature = (poses, *, nearest = None, free = None, threads = None))]
    fn ik_batch(
        &self,
        py: Python<'_>,
        poses: &Bound<'_, PyAny>,
        nearest: Option<&Bound<'_, PyAny>>,
        free: Option<&Bound<'_, PyAny>>,
        threads: Option<usize>,
    ) -> PyResult<BatchSolutions> {
        self.check_ik()?;
        let values = arrays::real(poses, "poses")?.expect("poses", &[None, Some(4), Some(4)])?;
        let m = values.shape[0];
        let targets = values
            .data
            .chunks_exact(16)
            .enumerate()
            .map(|(i, v)| arrays::pose(v, || format!("poses[{i}]")))
            .collect::<PyResult<Vec<Matrix4>>>()?;
        let options = self.options(m, true, nearest, free)?;
        let threads = threads_or_default(threads)?;
        let (k, n) = (&self.k, self.k.dof());
        let (targets, options) = (&targets, &options);
        let chunks = py.detach(|| {
            parallel::map_chunks(m, IK_CHUNK, threads, |range| {
                let mut scratch = IkScratch::default();
                let (mut q, mut singular) = (Vec::new(), Vec::new());
                let mut counts = Vec::with_capacity(range.len());
                for i in range {
                    let before = singular.len();
                    if let (Some(target), Some(&free)) = (targets.get(i), options.free.get(i)) {
                        let seed = options
                            .seeds
                            .as_ref()
                            .and_then(|s| s.get(i * n..(i + 1) * n));
                        solve_into(k, target, free, seed, &mut scratch, &mut q, &mut singular);
                    }
                    counts.push(singular.len() - before);
                }
                (q, singular, counts)
            })
        });
        let mut offsets = Vec::with_capacity(m + 1);
        offsets.push(0usize);
        let (mut q, mut singular) = (Vec::new(), Vec::new());
        for (chunk_q, chunk_singular, counts) in chunks {
            q.extend(chunk_q);
            singular.extend(chunk_singular);
            for c in counts {
                offsets.push(offsets.last().copied().unwrap_or(0) + c);
            }
        }
        BatchSolutions::new(py, n, q, singular, offsets)
    }

    fn __repr__(&self) -> String {
        format!(
            "<kinc.Chain {} ({} joints, IK {})>",
            self.label(),
            self.k.dof(),
            self.k.info.ik_class
        )
    }
}

/// The IK solutions of one pose: `q`, shape (k, n), and `singular`, shape (k,) (a singular
/// solution represents a continuum, e.g. a wrist with aligned axes). Iterating gives
/// `(q_row, singular)` pairs; `len()` is k.
#[pyclass(frozen, module = "kinc")]
struct Solutions {
    q: Py<PyArray2<f64>>,
    singular: Py<PyArray1<bool>>,
    len: usize,
}

impl Solutions {
    fn new(py: Python<'_>, n: usize, q: Vec<f64>, singular: Vec<bool>) -> PyResult<Solutions> {
        let len = singular.len();
        Ok(Solutions {
            q: matrix(py, len, n, q)?.unbind(),
            singular: singular.into_pyarray(py).unbind(),
            len,
        })
    }
}

#[pymethods]
impl Solutions {
    /// Joint values, one row per solution: shape (k, n).
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.q.bind(py).clone()
    }

    /// Whether each solution is a singular representative: shape (k,).
    #[getter]
    fn singular<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        self.singular.bind(py).clone()
    }

    fn __len__(&self) -> usize {
        self.len
    }

    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pairs = PyList::empty(py);
        let (q, singular) = (self.q.bind(py), self.singular.bind(py));
        for i in 0..self.len {
            pairs.append((q.get_item(i)?, singular.get_item(i)?))?;
        }
        pairs.as_any().try_iter().map(Bound::into_any)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let singular: Vec<bool> = self.singular.bind(py).to_vec()?;
        Ok(format!(
            "<kinc.Solutions: {} ({} singular)>",
            self.len,
            singular.iter().filter(|s| **s).count()
        ))
    }
}

/// The IK solutions of a batch of `m` poses, flat: `q` (total, n), `singular` (total,), and
/// `offsets` (m + 1,) such that pose i's solutions are rows `offsets[i]:offsets[i+1]`.
/// `batch[i]` is pose i's `Solutions`, `batch.counts` the number per pose, `len(batch)` is m.
#[pyclass(frozen, module = "kinc")]
struct BatchSolutions {
    q: Py<PyArray2<f64>>,
    singular: Py<PyArray1<bool>>,
    offsets: Vec<usize>,
}

impl BatchSolutions {
    fn new(
        py: Python<'_>,
        n: usize,
        q: Vec<f64>,
        singular: Vec<bool>,
        offsets: Vec<usize>,
    ) -> PyResult<BatchSolutions> {
        Ok(BatchSolutions {
            q: matrix(py, singular.len(), n, q)?.unbind(),
            singular: singular.into_pyarray(py).unbind(),
            offsets,
        })
    }
}

#[pymethods]
impl BatchSolutions {
    /// Every solution's joint values: shape (total, n).
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.q.bind(py).clone()
    }

    /// Every solution's singular flag: shape (total,).
    #[getter]
    fn singular<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        self.singular.bind(py).clone()
    }

    /// Where each pose's solutions start, and the total at the end: shape (m + 1,), int64.
    #[getter]
    fn offsets<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        let offsets: Vec<i64> = self.offsets.iter().map(|&o| o as i64).collect();
        offsets.into_pyarray(py)
    }

    /// The number of solutions of each pose: shape (m,), int64.
    #[getter]
    fn counts<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        let counts: Vec<i64> = self
            .offsets
            .windows(2)
            .map(|w| (w[1] - w[0]) as i64)
            .collect();
        counts.into_pyarray(py)
    }

    fn __len__(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }

    fn __getitem__(&self, py: Python<'_>, index: isize) -> PyResult<Solutions> {
        let m = self.__len__() as isize;
        let i = if index < 0 { index + m } else { index };
        if i < 0 || i >= m {
            return Err(PyIndexError::new_err(format!(
                "pose index {index} out of range for {m} poses"
            )));
        }
        let (start, end) = (self.offsets[i as usize], self.offsets[i as usize + 1]);
        let rows = PySlice::new(py, start as isize, end as isize, 1);
        let q = self
            .q
            .bind(py)
            .get_item(&rows)?
            .cast_into::<PyArray2<f64>>()?;
        let singular = self
            .singular
            .bind(py)
            .get_item(&rows)?
            .cast_into::<PyArray1<bool>>()?;
        Ok(Solutions {
            q: q.unbind(),
            singular: singular.unbind(),
            len: end - start,
        })
    }

    fn __repr__(&self) -> String {
        format!(
            "<kinc.BatchSolutions: {} poses, {} solutions>",
            self.__len__(),
            self.offsets.last().copied().unwrap_or(0)
        )
    }
}

/// kinc: robot kinematics from URDF, YAML and DH robot files — forward kinematics, Jacobians
/// and every inverse-kinematics solution, with numpy arrays.
#[pymodule]
#[pyo3(name = "kinc")]
fn kinc_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(loads, m)?)?;
    m.add_class::<Robot>()?;
    m.add_class::<Chain>()?;
    m.add_class::<Solutions>()?;
    m.add_class::<BatchSolutions>()?;
    m.add("RobotFileError", m.py().get_type::<RobotFileError>())?;
    m.add("RobotFileWarning", m.py().get_type::<RobotFileWarning>())?;
    m.add("POSE_TOLERANCE", arrays::POSE_TOLERANCE)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
