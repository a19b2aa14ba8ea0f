//! Pose files for `kinc ik --poses` and `kinc path --poses`: one pose per line,
//! `x,y,z,qx,qy,qz,qw` (metres, unit quaternion), with blank lines and `#` comments skipped
//! and an optional header line.

use crate::Failure;
use kinc::geom::Frame;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use std::path::Path;

/// The most bytes a pose file may have (about a million poses).
const MAX_POSE_FILE_BYTES: u64 = 256 << 20;

/// `x,y,z,qx,qy,qz,qw` as a pose; `what` names the value in errors (`--pose`, `poses.csv:3`).
pub fn parse(what: &str, text: &str) -> Result<Frame, Failure> {
    let v = crate::args::values(text).map_err(|e| Failure::Usage(format!("{what}: {e}")))?;
    let [x, y, z, qx, qy, qz, qw] = v[..] else {
        return Err(Failure::Usage(format!(
            "{what} needs 7 values x,y,z,qx,qy,qz,qw; got {}",
            v.len()
        )));
    };
    if v.iter().any(|x| !x.is_finite()) {
        return Err(Failure::Usage(format!(
            "{what}: every value must be finite"
        )));
    }
    // The norm of the quaternion scaled by its largest component first, so that no square
    // overflows (a norm of 1e200 is a scaled unit quaternion, not infinity).
    let largest = [qx, qy, qz, qw].iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    let scaled = Quaternion::new(qw, qx, qy, qz) / largest.max(f64::MIN_POSITIVE);
    let norm = largest * scaled.norm();
    if norm < 1e-9 {
        return Err(Failure::Usage(format!("{what}: the quaternion is zero")));
    }
    if (norm - 1.0).abs() > 1e-6 {
        let shown = if norm < 1e6 {
            format!("{norm:.6}")
        } else {
            format!("{norm:.3e}")
        };
        eprintln!("note: {what}: the quaternion has norm {shown}; using it divided by its norm");
    }
    let iso = Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_quaternion(scaled),
    );
    Ok(Frame::from_isometry(&iso))
}

/// The poses of a pose file, each with its line number; an error names the file and line.
///
/// A first line `x,y,z,qx,qy,qz,qw` is a header and skipped.
pub fn read(path: &Path) -> Result<Vec<(usize, Frame)>, Failure> {
    let shown = crate::args::shown_path(path);
    let bytes = kinc::front::read_limited(path, MAX_POSE_FILE_BYTES)
        .map_err(|d| Failure::Io(kinc::escape::lines(&d.message).into_owned()))?;
    let text = String::from_utf8(bytes)
        .map_err(|e| Failure::Usage(format!("{shown}: not UTF-8 text ({e})")))?;
    let mut poses = Vec::new();
    let mut first = true;
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        if std::mem::take(&mut first) && is_header(line) {
            continue;
        }
        let what = format!("{shown}:{}", i + 1);
        poses.push((i + 1, parse(&what, line)?));
    }
    if poses.is_empty() {
        return Err(Failure::Usage(format!(
            "{shown}: no poses (one `x,y,z,qx,qy,qz,qw` per line)"
        )));
    }
    Ok(poses)
}

/// Whether `line` is the header `x,y,z,qx,qy,qz,qw` (any case and spacing).
fn is_header(line: &str) -> bool {
    let names: String = line.chars().filter(|c| !c.is_whitespace()).collect();
    names.eq_ignore_ascii_case("x,y,z,qx,qy,qz,qw")
}
