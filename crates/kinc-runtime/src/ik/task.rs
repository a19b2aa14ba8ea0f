//! The pose components an IK task constrains, and the pose error they are read from.

/// The pose components an IK task constrains: `count` unit rows `r` over `[Δp; Δω]` (position
/// rows have their last three entries zero, rotation rows their first three), in the base
/// frame, and the length that position errors are measured against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Task {
    /// The rows; only the first `count` are used.
    pub rows: [[f64; 6]; 6],
    /// Number of constrained components.
    pub count: usize,
    /// The chain's size (m), at most 1: position errors count relative to it when they are
    /// compared with tolerances ([`Task::error`]), so an arm of 0.1 mm is solved as exactly,
    /// relative to its size, as one of a metre. Arms of a metre and more keep absolute
    /// tolerances (1).
    pub length: f64,
}

impl Task {
    /// The full pose: position and orientation.
    pub const POSE: Task = Task {
        rows: [
            [1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        ],
        count: 6,
        length: 1.0,
    };

    /// The position only.
    pub const POSITION: Task = Task {
        rows: [
            [1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            [0.0; 6],
            [0.0; 6],
            [0.0; 6],
        ],
        count: 3,
        length: 1.0,
    };

    /// Whether some row of the task constrains the orientation.
    ///
    /// ```
    /// use kinc_runtime::ik::Task;
    /// assert!(Task::POSE.constrains_rotation() && !Task::POSITION.constrains_rotation());
    /// ```
    pub fn constrains_rotation(&self) -> bool {
        self.rows[..self.count]
            .iter()
            .any(|row| row[3..].iter().any(|x| *x != 0.0))
    }

    /// Whether some row of the task constrains the position.
    ///
    /// ```
    /// use kinc_runtime::ik::Task;
    /// assert!(Task::POSE.constrains_position() && Task::POSITION.constrains_position());
    /// ```
    pub fn constrains_position(&self) -> bool {
        self.rows[..self.count]
            .iter()
            .any(|row| row[..3].iter().any(|x| *x != 0.0))
    }

    /// The task's components of a pose error `[Δp; Δω]` ([`pose_error`]): each row times it.
    ///
    /// ```
    /// use kinc_runtime::ik::Task;
    /// let e = [0.1, 0.2, 0.3, 0.0, 0.0, 0.5];
    /// assert_eq!(Task::POSITION.components(&e).collect::<Vec<_>>(), [0.1, 0.2, 0.3]);
    /// ```
    pub fn components<'a>(&'a self, e: &'a [f64; 6]) -> impl Iterator<Item = f64> + 'a {
        self.rows[..self.count]
            .iter()
            .map(move |row| row.iter().zip(e).map(|(r, x)| r * x).sum())
    }

    /// The task measured against a chain of size `length` (m; see [`Task::length`]).
    ///
    /// ```
    /// use kinc_runtime::ik::Task;
    /// assert_eq!(Task::POSE.with_length(0.25).length, 0.25);
    /// ```
    pub const fn with_length(self, length: f64) -> Task {
        Task { length, ..self }
    }

    /// The error that tolerances are compared with: the larger of the rotation error (rad) and
    /// the position error relative to [`Task::length`] (NaN for a non-finite pose).
    ///
    /// ```
    /// use kinc_runtime::ik::Task;
    /// let target = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    /// let mut actual = target;
    /// actual[0][3] = 1e-6;
    /// // A micrometre is a millionth of a 1 m arm, a thousandth of a 1 mm one.
    /// assert_eq!(Task::POSE.error(&target, &actual), 1e-6);
    /// assert!((Task::POSE.with_length(1e-3).error(&target, &actual) - 1e-3).abs() < 1e-15);
    /// ```
    pub fn error(&self, target: &[[f64; 4]; 4], actual: &[[f64; 4]; 4]) -> f64 {
        let (p, r) = self.residual(target, actual);
        if p.is_nan() || r.is_nan() {
            f64::NAN
        } else {
            (p / self.length).max(r)
        }
    }

    /// The task residual of `actual` against `target`: `(position error, rotation error)`, each
    /// the largest absolute constrained component (m, rad).
    pub fn residual(&self, target: &[[f64; 4]; 4], actual: &[[f64; 4]; 4]) -> (f64, f64) {
        let e = pose_error(target, actual);
        let mut position: f64 = 0.0;
        let mut rotation: f64 = 0.0;
        for (row, value) in self.rows[..self.count].iter().zip(self.components(&e)) {
            if value.is_nan() {
                return (f64::NAN, f64::NAN);
            }
            if row[..3].iter().any(|x| *x != 0.0) {
                position = position.max(value.abs());
            } else {
                rotation = rotation.max(value.abs());
            }
        }
        (position, rotation)
    }
}

/// `[Δp; Δω]`: the translation and the rotation (as a rotation vector, of length the rotation
/// angle, up to π) that take `actual` to `target`, in the base frame.
///
/// ```
/// let identity = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
/// let mut raised = identity;
/// raised[2][3] = 1e-3;
/// let e = kinc_runtime::ik::pose_error(&raised, &identity);
/// assert_eq!(e, [0.0, 0.0, 1e-3, 0.0, 0.0, 0.0]);
/// ```
pub fn pose_error(target: &[[f64; 4]; 4], actual: &[[f64; 4]; 4]) -> [f64; 6] {
    // R = R_t · R_aᵀ
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, entry) in row.iter_mut().enumerate() {
            *entry = (0..3).map(|k| target[i][k] * actual[j][k]).sum();
        }
    }
    let v = [r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]];
    let sin2 = crate::math::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); // 2 sin θ
    let cos = 0.5 * (r[0][0] + r[1][1] + r[2][2] - 1.0);
    let angle = crate::math::atan2(sin2, 2.0 * cos);
    let w = if cos < 0.0 && sin2 < 1e-6 {
        // Near a half turn the skew part vanishes (exactly, at π): the axis n comes from the
        // symmetric part, R + I ≈ 2 n nᵀ, its column of largest diagonal entry.
        let k = (0..3)
            .max_by(|&a, &b| r[a][a].total_cmp(&r[b][b]))
            .unwrap_or(0);
        let column = [r[0][k] + r[k][0], r[1][k] + r[k][1], r[2][k] + r[k][2]];
        let column = [
            column[0] + f64::from(u8::from(k == 0)) * 2.0,
            column[1] + f64::from(u8::from(k == 1)) * 2.0,
            column[2] + f64::from(u8::from(k == 2)) * 2.0,
        ];
        let norm = crate::math::sqrt(
            column[0] * column[0] + column[1] * column[1] + column[2] * column[2],
        );
        // The skew part, where it is not lost to rounding, gives the axis its sign.
        let sign = if column[0] * v[0] + column[1] * v[1] + column[2] * v[2] < 0.0 {
            -1.0
        } else {
            1.0
        };
        let scale = if norm > 0.0 { sign * angle / norm } else { 0.0 };
        [column[0] * scale, column[1] * scale, column[2] * scale]
    } else {
        let scale = if sin2 > 1e-300 { angle / sin2 } else { 0.5 };
        [v[0] * scale, v[1] * scale, v[2] * scale]
    };
    [
        target[0][3] - actual[0][3],
        target[1][3] - actual[1][3],
        target[2][3] - actual[2][3],
        w[0],
        w[1],
        w[2],
    ]
}
