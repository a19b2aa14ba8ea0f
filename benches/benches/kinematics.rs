//! The benchmark run: generated FK, Jacobian and batch FK against the `sin_cos` floor, kinc's
//! evaluator and `k`; IK peers (`rs-opw-kinematics`, `ik-geo` with its feature, `k`'s
//! `JacobianIkSolver`); all in one process, on the same seeded inputs.
//!
//! `cargo bench -p kinc-bench [--features ik-geo]`, then
//! `cargo run -p kinc-bench --release --bin report` writes `docs/BENCHMARKS.md`.

use criterion::{Bencher, BenchmarkId, Criterion, Throughput};
use kinc_bench::generated::{Irb2400, Irb6640, Kr6r9002, Panda, Planar3r, Ur5, Ur5e, Xarm6};
use kinc_bench::ik::{self, IkAccuracy};
use kinc_bench::k_peer::{self, KChain};
use kinc_bench::opw_peer::{self, Opw};
use kinc_bench::run::{self, EVAL, FLOOR, GENERATED, K, K_IK, OPW};
use kinc_bench::{Matrix4, floor, inputs, robots};
use kinc_runtime::Kinematics;
use serde_json::{Map, Value, json};
use std::hint::black_box;
use std::time::Duration;

/// Times `f` on the inputs in turn, one input per iteration, wrapping around.
fn cycle<T, R>(b: &mut Bencher<'_>, inputs: &[T], mut f: impl FnMut(&T) -> R) {
    assert!(inputs.len().is_power_of_two());
    let mask = inputs.len() - 1;
    let mut i = 0;
    b.iter(|| {
        let x = &inputs[i];
        i = (i + 1) & mask;
        f(black_box(x))
    });
}

/// FK, Jacobian and batch FK of one robot: the floor, generated code, evaluator and `k`.
fn fk_robot<R: Kinematics<N>, const N: usize>(c: &mut Criterion, label: &str, file: &str) {
    let chain = robots::chain(file);
    let configs = inputs::benchmark_configurations::<N>(&chain, label);
    let k = KChain::new(&chain);

    let mut group = c.benchmark_group(run::GROUP_FK);
    group.bench_with_input(BenchmarkId::new(FLOOR, label), &configs, |b, qs| {
        cycle(b, qs, floor::sin_cos_floor)
    });
    group.bench_with_input(BenchmarkId::new(GENERATED, label), &configs, |b, qs| {
        cycle(b, qs, R::fk_matrix)
    });
    group.bench_with_input(BenchmarkId::new(EVAL, label), &configs, |b, qs| {
        cycle(b, qs, |q| kinc::eval::fk(&chain, q))
    });
    group.bench_with_input(BenchmarkId::new(K, label), &configs, |b, qs| {
        cycle(b, qs, |q| k.fk_native(q))
    });
    group.finish();

    let mut group = c.benchmark_group(run::GROUP_JACOBIAN);
    group.bench_with_input(BenchmarkId::new(GENERATED, label), &configs, |b, qs| {
        cycle(b, qs, R::jacobian)
    });
    group.bench_with_input(BenchmarkId::new(EVAL, label), &configs, |b, qs| {
        cycle(b, qs, |q| kinc::eval::jacobian(&chain, q))
    });
    group.bench_with_input(BenchmarkId::new(K, label), &configs, |b, qs| {
        cycle(b, qs, |q| k.jacobian_native(q))
    });
    group.finish();

    let mut group = c.benchmark_group(run::GROUP_BATCH);
    group.throughput(Throughput::Elements(configs.len() as u64));
    let mut out = vec![[[0.0; 4]; 4]; configs.len()];
    group.bench_with_input(BenchmarkId::new(GENERATED, label), &configs, |b, qs| {
        b.iter(|| {
            R::fk_batch(black_box(qs), black_box(&mut out));
        })
    });
    group.finish();
}

/// IK of one robot, kinc's (`kinc_ik`, the generated `ik_matrix`) and every peer's that has
/// it; returns each solver's accuracy over the same poses.
fn ik_robot<R: Kinematics<6>, S: AsRef<[[f64; 6]]>>(
    c: &mut Criterion,
    label: &str,
    file: &str,
    kinc_ik: impl Fn(&Matrix4) -> S,
) -> Map<String, Value> {
    let chain = robots::chain(file);
    let configs = inputs::benchmark_configurations::<6>(&chain, label);
    let poses: Vec<Matrix4> = configs.iter().map(R::fk_matrix).collect();
    let mut accuracy = Map::new();
    let mut record = |solver: &str, stats: IkAccuracy| {
        accuracy.insert(solver.to_string(), stats.to_json());
    };
    let mut group = c.benchmark_group(run::GROUP_IK);

    // kinc's own IK (the generated `ik_matrix`), on the same poses as the peers.
    record(
        GENERATED,
        ik::accuracy(&configs, R::fk_matrix, |_, pose| {
            kinc_ik(pose).as_ref().to_vec()
        }),
    );
    group.bench_with_input(BenchmarkId::new(GENERATED, label), &poses, |b, poses| {
        cycle(b, poses, &kinc_ik)
    });

    if let Some(opw) = Opw::for_robot(label) {
        record(
            OPW,
            ik::accuracy(&configs, R::fk_matrix, |_, pose| {
                opw.ik_native(&opw_peer::pose_from_matrix(pose))
            }),
        );
        let native: Vec<_> = poses.iter().map(opw_peer::pose_from_matrix).collect();
        group.bench_with_input(BenchmarkId::new(OPW, label), &native, |b, native| {
            cycle(b, native, |pose| opw.ik_native(pose))
        });
    }

    #[cfg(feature = "ik-geo")]
    if let Some(geo) = kinc_bench::ikgeo_peer::IkGeo::for_robot(label) {
        record(
            run::IK_GEO,
            ik::accuracy(&configs, R::fk_matrix, |_, pose| geo.exact_solutions(pose)),
        );
        let native: Vec<_> = poses.iter().map(|m| geo.target(m)).collect();
        group.bench_with_input(
            BenchmarkId::new(run::IK_GEO, label),
            &native,
            |b, native| cycle(b, native, |target| geo.ik_native(target)),
        );
    }

    let k = KChain::new(&chain);
    let solver = k_peer::ik_solver();
    let seeds = inputs::nearby_seeds(&configs, run::K_IK_SEED_RADIUS);
    let targets: Vec<_> = poses.iter().map(k_peer::isometry_from_matrix).collect();
    record(
        K_IK,
        ik::accuracy(&configs, R::fk_matrix, |i, _| {
            k.ik(&solver, &seeds[i], &targets[i]).into_iter().collect()
        }),
    );
    let cases: Vec<_> = seeds.iter().zip(&targets).collect();
    group.bench_with_input(BenchmarkId::new(K_IK, label), &cases, |b, cases| {
        cycle(b, cases, |(seed, target)| k.ik(&solver, &seed[..], target))
    });
    group.finish();
    accuracy
}

fn main() {
    let load_start = run::load_average();
    let ticks_start = run::CpuTicks::now();
    let date = run::command_output("date", &["-u", "+%Y-%m-%d %H:%M UTC"]);
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .configure_from_args();

    fk_robot::<Ur5e, 6>(&mut c, "ur5e", "ur5e.yaml");
    fk_robot::<Panda, 7>(&mut c, "panda", "panda.yaml");
    fk_robot::<Planar3r, 3>(&mut c, "planar_3r", "planar_3r.yaml");

    let mut accuracy = Map::new();
    accuracy.insert(
        "irb2400".into(),
        ik_robot::<Irb2400, _>(&mut c, "irb2400", "irb2400.yaml", Irb2400::ik_matrix).into(),
    );
    accuracy.insert(
        "kr6r900_2".into(),
        ik_robot::<Kr6r9002, _>(&mut c, "kr6r900_2", "kr6r900_2.yaml", Kr6r9002::ik_matrix).into(),
    );
    accuracy.insert(
        "irb6640".into(),
        ik_robot::<Irb6640, _>(&mut c, "irb6640", "irb6640.yaml", Irb6640::ik_matrix).into(),
    );
    accuracy.insert(
        "ur5".into(),
        ik_robot::<Ur5, _>(&mut c, "ur5", "ur5.yaml", Ur5::ik_matrix).into(),
    );
    accuracy.insert(
        "xarm6".into(),
        ik_robot::<Xarm6, _>(&mut c, "xarm6", "xarm6.yaml", Xarm6::ik_matrix).into(),
    );

    c.final_summary();

    let (cpu, cpus) = run::cpu();
    let others_load = ticks_start
        .zip(run::CpuTicks::now())
        .map(|(start, end)| start.others_load(&end, cpus));
    let info = json!({
        "date": date,
        "cpu": cpu,
        "logical_cpus": cpus,
        "load_start": load_start,
        "load_end": run::load_average(),
        "others_load": others_load,
        "rustc": run::command_output("rustc", &["--version"]),
        "features": if cfg!(feature = "ik-geo") { vec!["ik-geo"] } else { vec![] },
        "args": std::env::args().skip(1).collect::<Vec<_>>(),
        "inputs": inputs::COUNT,
        "warm_up_s": 1,
        "measurement_s": 3,
        "ik_accuracy": accuracy,
    });
    let path = run::run_file();
    let written = std::fs::create_dir_all(run::criterion_dir())
        .and_then(|()| std::fs::write(&path, format!("{info:#}\n")));
    match written {
        Ok(()) => eprintln!("run file: {}", path.display()),
        Err(e) => eprintln!("cannot write {}: {e}", path.display()),
    }
}
