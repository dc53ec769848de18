//! `cosim hildebrandt`: the study, its tables on the terminal, and in the
//! output folder the CSV files, the SVG plots and report.html.

use crate::Error;
use crate::{campaign, html, plots, report};
use clap::Args;
use cosim::table::Table;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Args, Debug)]
pub struct Command {
    /// Folder with the packaged FMUs and the .ssv parameter files
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
    /// Output folder for the CSV files, SVG plots and report.html
    #[arg(long, default_value = "out/hildebrandt2005")]
    out: PathBuf,
    /// Worker threads (1 or more)
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u16).range(1..))]
    threads: u16,
}

pub fn run(a: Command) -> Result<(), Error> {
    let started = Instant::now();
    let bar: std::sync::OnceLock<cosim::progress::Progress> = std::sync::OnceLock::new();
    let study = campaign::run(&a.dist, usize::from(a.threads), &|n, total, name| {
        bar.get_or_init(|| cosim::progress::Progress::new(total, "runs")).finished(n, name);
    })?;
    if let Some(b) = bar.get() {
        b.finish();
    }
    let simulated = started.elapsed().as_secs_f64();
    let tables = [
        report::bandwidth(&study),
        report::tracking(&study),
        report::modelling(&study),
        report::stiffness(&study),
        report::frequency_response(&study),
    ];
    for t in &tables[..4] {
        println!("\n{}", t.text());
    }
    println!("{}", report::stiffness_verdict(&study));
    write_all(&study, &a.out, &tables, simulated, started)
}

fn write_all(study: &campaign::Study, out: &Path, tables: &[Table], simulated: f64, started: Instant) -> Result<(), Error> {
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let write = |name: &str, text: String| {
        let path = out.join(name);
        std::fs::write(&path, text).map_err(|e| Error::io(&path, e))
    };
    for t in tables {
        write(&format!("{}.csv", t.id.replace('-', "_")), t.csv())?;
    }
    for r in &study.tracking {
        write(&report::run_file(r), r.trace.every(10).to_csv())?;
    }
    plots::all(study, out)?;
    let loops = crate::hysteresis::loops(&study.joints)?;
    write("hysteresis_loop.csv", loops.csv(&crate::hysteresis::X, &crate::hysteresis::Y))?;
    loops.plot(
        &out.join("hysteresis.svg"),
        "Slow cycle of joint 1's valves, the plant alone (H-SPEC)",
        &crate::hysteresis::X,
        &crate::hysteresis::Y,
    )?;
    println!(
        "Hysteresis loop (slow valve cycle of joint 1, tau1 against q1 at mid-stroke): {} N m with the muscles' friction, {} N m without",
        cosim::format::sig(loops.on.width, 3),
        cosim::format::sig(loops.off.width, 3)
    );
    // The report states the wall time of everything before it.
    let wall = started.elapsed().as_secs_f64();
    let path = html::write(study, out, tables, simulated, wall, &loops)?;
    let total = started.elapsed().as_secs_f64();
    write(
        "timing.csv",
        format!(
            "{},{},{}\n{simulated:.2},{wall:.2},{total:.2}\n",
            cosim::format::column("runs", "s"),
            cosim::format::column("runs and files", "s"),
            cosim::format::column("all", "s")
        ),
    )?;
    eprintln!("  the runs in {simulated:.2} s, everything in {total:.2} s of wall time");
    println!("\nWrote CSV files, SVG plots and {} to {}", path.file_name().map_or("".into(), |f| f.to_string_lossy()), out.display());
    Ok(())
}
