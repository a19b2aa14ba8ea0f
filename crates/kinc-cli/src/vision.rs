//! `kinc project` and `kinc triangulate`: a robot's cameras at a configuration (seed chapter,
//! Sections 4.5 and 4.7.3).

use crate::Failure;
use crate::args::{self, RobotArg};
use crate::output::{self, AxisReport, FormatArg, Name, Num, nums, text};
use kinc::model::Model;
use kinc_analysis::vision::{self, CameraView, Pixel};
use nalgebra::Vector3;
use serde::Serialize;
use std::collections::HashMap;
use std::fmt;

/// `kinc project` arguments.
#[derive(Debug, clap::Args)]
pub struct ProjectArgs {
    #[command(flatten)]
    pub robot: RobotArg,
    /// The camera.
    #[arg(long)]
    pub camera: String,
    /// The point, in metres.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub point: String,
    /// The frame the point is given in [default: the robot's root link].
    #[arg(long)]
    pub frame: Option<String>,
    #[command(flatten)]
    pub joints: JointsArg,
    #[command(flatten)]
    pub format: FormatArg,
}

/// `kinc triangulate` arguments.
#[derive(Debug, clap::Args)]
pub struct TriangulateArgs {
    #[command(flatten)]
    pub robot: RobotArg,
    /// The two cameras.
    #[arg(long, value_name = "LEFT,RIGHT")]
    pub cameras: String,
    /// The feature's pixel in each camera: `u` for a one-dimensional image, `u:v` otherwise.
    #[arg(long, value_name = "U1[:V1],U2[:V2]", allow_hyphen_values = true)]
    pub pixels: String,
    /// The frame to report the point in [default: the robot's root link].
    #[arg(long)]
    pub frame: Option<String>,
    #[command(flatten)]
    pub joints: JointsArg,
    /// Image error bound in pixels for the localizability ellipsoid (k = atan(pixels / f)).
    #[arg(long, default_value_t = 1.0)]
    pub pixel_error: f64,
    #[command(flatten)]
    pub format: FormatArg,
}

/// `--joint NAME=VALUE`, repeated: the whole robot's configuration.
#[derive(Debug, clap::Args)]
pub struct JointsArg {
    /// A joint position, NAME=VALUE (repeat; joints not named are at 0).
    #[arg(long = "joint", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub joints: Vec<String>,
}

impl JointsArg {
    /// The positions by joint name, each joint checked against the robot.
    fn positions(&self, model: &Model) -> Result<HashMap<String, f64>, Failure> {
        let mut positions = HashMap::new();
        for spec in &self.joints {
            let Some((name, value)) = spec.split_once('=') else {
                return Err(Failure::Usage(format!(
                    "--joint expects NAME=VALUE, got `{spec}`"
                )));
            };
            let name = name.trim();
            if model.joint(name).is_none() {
                let names = model.robot().joints.iter().map(|j| j.name.as_str());
                let hint = kinc::diag::did_you_mean(name, names)
                    .map(|s| format!(" (did you mean `{s}`?)"))
                    .unwrap_or_default();
                return Err(Failure::Usage(format!("no joint named `{name}`{hint}")));
            }
            let value = args::expression(value.trim())
                .map_err(|e| Failure::Usage(format!("--joint {spec}: {e}")))?;
            positions.insert(name.to_string(), value);
        }
        Ok(positions)
    }
}

fn view(
    model: &Model,
    camera: &str,
    frame: &str,
    positions: &HashMap<String, f64>,
) -> Result<CameraView, Failure> {
    CameraView::new(model, camera, frame, positions).map_err(|e| Failure::Usage(e.to_string()))
}

/// Projects a point into a camera.
pub fn project(request: &ProjectArgs) -> Result<(), Failure> {
    let model = request.robot.load()?;
    let positions = request.joints.positions(&model)?;
    let frame = request
        .frame
        .clone()
        .unwrap_or_else(|| model.root().name.clone());
    let point =
        args::values(&request.point).map_err(|e| Failure::Usage(format!("--point: {e}")))?;
    let [x, y, z] = point[..] else {
        return Err(Failure::Usage(format!(
            "--point needs three values, got {}",
            point.len()
        )));
    };
    let camera = view(&model, &request.camera, &frame, &positions)?;
    let p = Vector3::new(x, y, z);
    let local = camera.pose.inverse().apply(&p);
    let pixel = camera
        .project(&p)
        .map_err(|e| Failure::Usage(e.to_string()))?;
    let sees = camera.sees(pixel);
    let report = ProjectReport {
        camera: Name(request.camera.clone()),
        camera_coordinates: nums(local.iter().copied()),
        frame: Name(frame),
        in_image: sees,
        point: nums([x, y, z]),
        u: Num(pixel.u),
        v: Num(pixel.v),
    };
    output::print(&report, request.format.format)
}

/// A point projected into a camera.
#[derive(Debug, Serialize)]
struct ProjectReport {
    camera: Name,
    camera_coordinates: Vec<Num>,
    frame: Name,
    in_image: bool,
    point: Vec<Num>,
    u: Num,
    v: Num,
}

impl fmt::Display for ProjectReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "point {} in {} is {} in {} coordinates",
            output::text_nums(&self.point),
            self.frame,
            output::text_nums(&self.camera_coordinates),
            self.camera
        )?;
        writeln!(
            f,
            "pixel u = {}, v = {} ({})",
            text(self.u.0),
            text(self.v.0),
            if self.in_image {
                "on the image"
            } else {
                "off the image"
            }
        )
    }
}

fn pixel(text: &str) -> Result<Pixel, Failure> {
    let mut parts = text.split(':');
    let u = parts.next().unwrap_or("");
    let v = parts.next();
    if parts.next().is_some() {
        return Err(Failure::Usage(format!(
            "--pixels: `{text}` is not U or U:V"
        )));
    }
    let number =
        |s: &str| args::expression(s.trim()).map_err(|e| Failure::Usage(format!("--pixels: {e}")));
    Ok(Pixel::new(
        number(u)?,
        v.map(number).transpose()?.unwrap_or(0.0),
    ))
}

/// Triangulates a feature seen by two cameras.
pub fn triangulate(request: &TriangulateArgs) -> Result<(), Failure> {
    let model = request.robot.load()?;
    let positions = request.joints.positions(&model)?;
    let frame = request
        .frame
        .clone()
        .unwrap_or_else(|| model.root().name.clone());
    let names: Vec<&str> = request.cameras.split(',').map(str::trim).collect();
    let pixels: Vec<&str> = request.pixels.split(',').map(str::trim).collect();
    let ([a, b], [pa, pb]) = (&names[..], &pixels[..]) else {
        return Err(Failure::Usage(
            "--cameras and --pixels each take two comma-separated entries".into(),
        ));
    };
    if !(request.pixel_error.is_finite() && request.pixel_error >= 0.0) {
        return Err(Failure::Usage(
            "--pixel-error must be a non-negative number".into(),
        ));
    }
    let (va, vb) = (
        view(&model, a, &frame, &positions)?,
        view(&model, b, &frame, &positions)?,
    );
    let (pa, pb) = (pixel(pa)?, pixel(pb)?);
    let found = vision::triangulate(&va, pa, &vb, pb).map_err(|e| Failure::Usage(e.to_string()))?;
    let e = vision::localizability(&va, pa, &vb, pb, request.pixel_error)
        .map_err(|e| Failure::Usage(e.to_string()))?;
    let report = TriangulateReport {
        cameras: [a.to_string(), b.to_string()],
        frame: Name(frame),
        gap: Num(found.gap),
        k: Num(e.k),
        localizability: AxisReport::all(&e.axes),
        oculomotor_jacobian: (0..3)
            .map(|r| nums(e.jacobian.row(r).iter().copied()))
            .collect(),
        point: nums(found.point.iter().copied()),
        ranges: nums(found.ranges),
        pixel_error: request.pixel_error,
    };
    output::print(&report, request.format.format)
}

/// A feature triangulated from two cameras, with its localizability ellipsoid.
#[derive(Debug, Serialize)]
struct TriangulateReport {
    cameras: [String; 2],
    frame: Name,
    gap: Num,
    k: Num,
    localizability: Vec<AxisReport>,
    oculomotor_jacobian: Vec<Vec<Num>>,
    point: Vec<Num>,
    ranges: Vec<Num>,
    /// The image error bound the ellipsoid is for (px).
    #[serde(skip)]
    pixel_error: f64,
}

impl fmt::Display for TriangulateReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "point {} in {} (rays {} m apart; {} m and {} m from the pinholes)",
            output::text_nums(&self.point),
            self.frame,
            text(self.gap.0),
            text(self.ranges[0].0),
            text(self.ranges[1].0)
        )?;
        writeln!(
            f,
            "localizability for ±{} px (k = {} rad):",
            text(self.pixel_error),
            text(self.k.0)
        )?;
        for a in &self.localizability {
            writeln!(
                f,
                "  {} m along {}",
                text(a.length.0),
                output::text_nums(&a.direction)
            )?;
        }
        Ok(())
    }
}
