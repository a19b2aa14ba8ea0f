//! The fixed-capacity containers of IK: the solutions `ik` returns, the candidates a closed
//! form produces, and the [`Sink`] trait for anything else that takes solutions.

/// Up to `CAP` joint configurations of `N` joints, each with a flag saying whether it is a
/// representative of a singular (degenerate or boundary) case. No heap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solutions<const N: usize, const CAP: usize> {
    q: [[f64; N]; CAP],
    singular: [bool; CAP],
    len: usize,
    truncated: bool,
}

impl<const N: usize, const CAP: usize> Default for Solutions<N, CAP> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize, const CAP: usize> Solutions<N, CAP> {
    /// No solutions.
    pub const fn new() -> Self {
        Solutions {
            q: [[0.0; N]; CAP],
            singular: [false; CAP],
            len: 0,
            truncated: false,
        }
    }

    /// Appends a solution; returns `false` (and marks the set truncated) when full.
    pub fn push(&mut self, q: [f64; N], singular: bool) -> bool {
        if self.len == CAP {
            self.truncated = true;
            return false;
        }
        self.q[self.len] = q;
        self.singular[self.len] = singular;
        self.len += 1;
        true
    }

    /// Number of solutions.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Whether solutions were dropped because the container was full.
    pub fn truncated(&self) -> bool {
        self.truncated
    }

    /// The solutions as a slice.
    pub fn as_slice(&self) -> &[[f64; N]] {
        &self.q[..self.len]
    }

    /// The solutions, mutably.
    pub fn as_mut_slice(&mut self) -> &mut [[f64; N]] {
        &mut self.q[..self.len]
    }

    /// Solution `i`.
    pub fn get(&self, i: usize) -> Option<&[f64; N]> {
        self.as_slice().get(i)
    }

    /// Marks solution `i` a singular representative.
    pub(crate) fn mark_singular(&mut self, i: usize) {
        if i < self.len {
            self.singular[i] = true;
        }
    }

    /// Whether solution `i` is a singular representative.
    pub fn is_singular(&self, i: usize) -> bool {
        i < self.len && self.singular[i]
    }

    /// `(q, singular)` pairs.
    pub fn iter(&self) -> impl Iterator<Item = (&[f64; N], bool)> {
        self.as_slice()
            .iter()
            .zip(self.singular[..self.len].iter().copied())
    }

    /// Orders the solutions by Euclidean joint-space distance to `seed`, nearest first.
    pub fn sort_by_distance(&mut self, seed: &[f64; N]) {
        // Insertion sort: no allocation, and the sets are small.
        for i in 1..self.len {
            let mut j = i;
            while j > 0 && distance(&self.q[j], seed) < distance(&self.q[j - 1], seed) {
                self.q.swap(j, j - 1);
                self.singular.swap(j, j - 1);
                j -= 1;
            }
        }
    }

    /// The solution nearest to `seed`.
    pub fn nearest(&self, seed: &[f64; N]) -> Option<&[f64; N]> {
        self.as_slice()
            .iter()
            .min_by(|a, b| distance(a, seed).total_cmp(&distance(b, seed)))
    }
}

/// Up to `CAP` closed-form candidates: joint values with their sines and cosines (known from
/// the subproblems, so checking a candidate by FK costs no trigonometry) and singular flags.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidates<const N: usize, const CAP: usize> {
    q: [[f64; N]; CAP],
    sin: [[f64; N]; CAP],
    cos: [[f64; N]; CAP],
    singular: [bool; CAP],
    len: usize,
}

impl<const N: usize, const CAP: usize> Default for Candidates<N, CAP> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize, const CAP: usize> Candidates<N, CAP> {
    /// No candidates.
    pub const fn new() -> Self {
        Candidates {
            q: [[0.0; N]; CAP],
            sin: [[0.0; N]; CAP],
            cos: [[0.0; N]; CAP],
            singular: [false; CAP],
            len: 0,
        }
    }

    /// Appends a candidate; returns `false` when full.
    pub fn push(&mut self, q: [f64; N], sin: [f64; N], cos: [f64; N], singular: bool) -> bool {
        if self.len == CAP {
            return false;
        }
        self.q[self.len] = q;
        self.sin[self.len] = sin;
        self.cos[self.len] = cos;
        self.singular[self.len] = singular;
        self.len += 1;
        true
    }

    /// Number of candidates.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The joint values of the candidates.
    pub fn as_slice(&self) -> &[[f64; N]] {
        &self.q[..self.len]
    }

    /// `(q, sin q, cos q, singular)` for each candidate.
    pub fn iter(&self) -> impl Iterator<Item = (&[f64; N], &[f64; N], &[f64; N], bool)> {
        (0..self.len).map(|i| (&self.q[i], &self.sin[i], &self.cos[i], self.singular[i]))
    }
}

impl<const N: usize, const CAP: usize> AsRef<[[f64; N]]> for Solutions<N, CAP> {
    fn as_ref(&self) -> &[[f64; N]] {
        self.as_slice()
    }
}

/// A set of IK solutions with their singular flags: what
/// [`InverseKinematics::ik_with`](crate::InverseKinematics::ik_with) returns.
pub trait SolutionSet<const N: usize>: AsRef<[[f64; N]]> {
    /// Whether solution `i` is a singular representative.
    fn is_singular(&self, i: usize) -> bool;
}

impl<const N: usize, const CAP: usize> SolutionSet<N> for Solutions<N, CAP> {
    fn is_singular(&self, i: usize) -> bool {
        Solutions::is_singular(self, i)
    }
}

fn distance<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>()
}

/// Where solutions go: a [`Solutions`] container, or anything else that takes them.
pub trait Sink<const N: usize> {
    /// Takes a solution; returns `false` when it cannot take more.
    fn push(&mut self, q: [f64; N], singular: bool) -> bool;
}

impl<const N: usize, const CAP: usize> Sink<N> for Solutions<N, CAP> {
    fn push(&mut self, q: [f64; N], singular: bool) -> bool {
        Solutions::push(self, q, singular)
    }
}
