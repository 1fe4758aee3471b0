//! `seatlab pressure`: comfort metrics of pressure maps (measured exports or simulated maps).
//!
//! - `analyze MAP` — reads one export (plain CSV matrix, XSENSOR X3, Tekscan ASCII; detected),
//!   averages the chosen frames, and reports per frame and sensor the totals, then the body-map
//!   zone table and Mergl's criteria for the cushion (first sensor) and backrest (second sensor,
//!   or `--part backrest` for a single-sensor file).
//! - `compare --subjects A B … --sim SIM` — correlates the simulated map with the subject group
//!   (share of zone parameters inside the subjects' [min, max]); optional spider charts.

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand, ValueEnum};
use seatlab_comfort::analysis::{Analysis, AnalysisOptions, analyse};
use seatlab_comfort::anthropometry::{Occupant, Sex};
use seatlab_comfort::bodymap::{AlignOverride, Part};
use seatlab_comfort::correlate::correlate;
use seatlab_comfort::mat::MatSpec;
use seatlab_comfort::plot::{MapPanel, from_correlation, pressure_map, spider};
use seatlab_comfort::read::{self, Format, ReadOptions, Recording, vendor_difference};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct PressureArgs {
    #[command(subcommand)]
    command: PressureCommand,
}

#[derive(Subcommand)]
enum PressureCommand {
    /// Totals, body-map zones and Mergl criteria of one pressure-mat export.
    Analyze(AnalyzeArgs),
    /// Correlate a simulated map with a group of subjects' maps.
    Compare(CompareArgs),
}

#[derive(Clone, Copy, ValueEnum)]
enum FormatArg {
    Auto,
    Csv,
    Xsensor,
    Tekscan,
}

#[derive(Clone, Copy, ValueEnum)]
enum PartArg {
    Cushion,
    Backrest,
}

/// Options shared by `analyze` and `compare`: how to read a map and how to lay the body map.
#[derive(Args, Clone)]
struct MapOptions {
    /// Mat: a preset (px100, px100-48, lx100, conformat, ideal) or a .toml mat file; gives the
    /// pitch of files that do not state it.
    #[arg(long, default_value = "px100")]
    mat: String,
    /// Export layout (detected by default).
    #[arg(long, value_enum, default_value = "auto")]
    format: FormatArg,
    /// Unit of files that do not name one (kPa, g/cm2, N/cm2, mmHg, psi); default kPa.
    #[arg(long)]
    units: Option<String>,
    /// Occupant as STATURE,MASS[,m|f]: stature in cm (or mm if > 300), mass in kg; default the
    /// ANSUR II male median (175.5 cm, 84.6 kg).
    #[arg(long)]
    subject: Option<String>,
    /// Part of a single-sensor file (two-sensor files: cushion first, backrest second).
    #[arg(long, value_enum, default_value = "cushion")]
    part: PartArg,
    /// Frames to average, FIRST:LAST (1-based positions in the file); default all.
    #[arg(long)]
    frames: Option<String>,
    /// Symmetrise each map about the body midline before the zone analysis.
    #[arg(long)]
    symmetrise: bool,
    /// Backrest lateral-edge correction: fill gaps of up to N unloaded cells inside a row.
    #[arg(long, default_value_t = 0)]
    edge_fill: usize,
    /// Shift the automatically aligned body map sideways (mm, map x).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    shift_x: f64,
    /// Shift the body map along the body's forward (cushion) / upward (backrest) axis (mm).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    shift_forward: f64,
    /// Reverse the detected forward direction.
    #[arg(long)]
    flip: bool,
    /// Swap the occupant's left and right.
    #[arg(long)]
    swap_lr: bool,
}

#[derive(Args)]
struct AnalyzeArgs {
    /// The pressure-mat export.
    map: PathBuf,
    #[command(flatten)]
    opts: MapOptions,
    /// Print one JSON object instead of tables.
    #[arg(long)]
    json: bool,
    /// Write the zone tables as CSV.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Write the pressure-map picture (.png or .svg) with the zone grid.
    #[arg(long)]
    picture: Option<PathBuf>,
}

#[derive(Args)]
struct CompareArgs {
    /// The subjects' exports.
    #[arg(long, num_args = 1.., required = true)]
    subjects: Vec<PathBuf>,
    /// The simulated map (e.g. written by the virtual mat as a CSV matrix in kPa).
    #[arg(long)]
    sim: PathBuf,
    #[command(flatten)]
    opts: MapOptions,
    /// Print one JSON object instead of tables.
    #[arg(long)]
    json: bool,
    /// Write spider charts (<part>_spider.png and .svg) into this directory.
    #[arg(long)]
    plot_dir: Option<PathBuf>,
}

pub fn run(a: PressureArgs) -> Result<()> {
    match a.command {
        PressureCommand::Analyze(a) => analyze(a),
        PressureCommand::Compare(a) => compare(a),
    }
}

fn mat_of(name: &str) -> Result<MatSpec> {
    if name.ends_with(".toml") {
        let text =
            std::fs::read_to_string(name).with_context(|| format!("reading mat file {name}"))?;
        return MatSpec::from_toml_str(&text).with_context(|| format!("in {name}"));
    }
    Ok(MatSpec::preset(name)?)
}

fn occupant_of(s: Option<&str>) -> Result<Occupant> {
    let Some(s) = s else {
        return Ok(Occupant::m50());
    };
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if !(2..=3).contains(&parts.len()) {
        bail!("--subject expects STATURE,MASS[,m|f], got '{s}'");
    }
    let num = |t: &str, what: &str| {
        t.parse::<f64>()
            .with_context(|| format!("--subject: {what} '{t}' is not a number"))
    };
    let stature = num(parts[0], "stature")?;
    let stature_mm = if stature > 300.0 {
        stature
    } else {
        stature * 10.0
    };
    let sex = match parts.get(2).map(|t| t.to_ascii_lowercase()) {
        None => Sex::Male,
        Some(t) if t == "m" || t == "male" => Sex::Male,
        Some(t) if t == "f" || t == "female" => Sex::Female,
        Some(t) => bail!("--subject: sex '{t}' must be m or f"),
    };
    Ok(Occupant::new(stature_mm, num(parts[1], "mass")?, sex)?)
}

fn window_of(s: Option<&str>) -> Result<Option<(usize, usize)>> {
    let Some(s) = s else { return Ok(None) };
    let (a, b) = s.split_once(':').unwrap_or((s, s));
    let p = |t: &str| {
        t.trim()
            .parse::<usize>()
            .with_context(|| format!("--frames expects FIRST:LAST, got '{s}'"))
    };
    Ok(Some((p(a)?, p(b)?)))
}

fn read_map_file(path: &Path, o: &MapOptions, mat: &MatSpec) -> Result<Recording> {
    let unit = o.units.as_deref().map(str::parse).transpose()?;
    let ropts = ReadOptions {
        unit,
        pitch_mm: (mat.pitch_row_mm, mat.pitch_col_mm),
    };
    let rec = match o.format {
        FormatArg::Auto => read::read_file(path, &ropts)?,
        f => {
            let fmt = match f {
                FormatArg::Csv => Format::CsvMatrix,
                FormatArg::Xsensor => Format::XsensorX3,
                _ => Format::Tekscan,
            };
            let name = path.display().to_string();
            let text = std::fs::read_to_string(path).with_context(|| format!("reading {name}"))?;
            read::read_as(fmt, &text, &ropts).map_err(|e| e.in_file(&name))?
        }
    };
    Ok(rec)
}

/// Analyses each sensor's window mean: (sensor name, analysis) in sensor order.
fn analyse_recording(rec: &Recording, o: &MapOptions) -> Result<Vec<(String, Analysis)>> {
    let occupant = occupant_of(o.subject.as_deref())?;
    let align = AlignOverride {
        shift_x_mm: o.shift_x,
        shift_forward_mm: o.shift_forward,
        flip: o.flip,
        swap_left_right: o.swap_lr,
    };
    let maps = rec.window_mean(window_of(o.frames.as_deref())?)?;
    if maps.len() > 2 {
        bail!(
            "{} sensors per frame: expected 1 (cushion or backrest) or 2 (cushion, backrest)",
            maps.len()
        );
    }
    let single = match o.part {
        PartArg::Cushion => Part::Cushion,
        PartArg::Backrest => Part::Backrest,
    };
    Ok(maps
        .into_iter()
        .enumerate()
        .map(|(i, (name, m))| {
            let part = if i == 1 { Part::Backrest } else { single };
            let opts = AnalysisOptions {
                part,
                occupant,
                align,
                symmetrise: o.symmetrise,
                lateral_gap_fill: o.edge_fill,
            };
            (name, analyse(&m, &opts))
        })
        .collect())
}

fn analyze(a: AnalyzeArgs) -> Result<()> {
    let mat = mat_of(&a.opts.mat)?;
    let rec = read_map_file(&a.map, &a.opts, &mat)?;
    let results = analyse_recording(&rec, &a.opts)?;
    if let Some(p) = &a.picture {
        let titles: Vec<String> = results
            .iter()
            .map(|(n, r)| format!("{} — {n}", part_name(r)))
            .collect();
        let panels: Vec<MapPanel> = results
            .iter()
            .zip(&titles)
            .map(|((_, r), t)| MapPanel {
                title: t,
                map: &r.map,
                body: r.body_map.as_ref(),
            })
            .collect();
        pressure_map(p, &panels, None)?;
    }
    if let Some(p) = &a.csv {
        std::fs::write(p, zone_csv(&results))
            .with_context(|| format!("writing {}", p.display()))?;
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&analyze_json(&a.map, &rec, &mat, &results))?
        );
    } else {
        print_tables(&a.map, &rec, &results);
    }
    Ok(())
}

fn part_name(a: &Analysis) -> &'static str {
    match a.part {
        Part::Cushion => "cushion",
        Part::Backrest => "backrest",
    }
}

fn analyze_json(
    path: &Path,
    rec: &Recording,
    mat: &MatSpec,
    results: &[(String, Analysis)],
) -> Value {
    let frames: Vec<Value> = rec
        .frames
        .iter()
        .map(|f| {
            let sensors: Vec<Value> = f
                .sensors
                .iter()
                .map(|s| {
                    let t = s.map.totals();
                    json!({
                        "sensor": s.name, "rows": s.map.rows, "cols": s.map.cols,
                        "pitch_mm": [s.map.pitch_row_mm, s.map.pitch_col_mm],
                        "totals": t, "vendor": s.vendor,
                        "vendor_max_abs_difference": s.vendor.as_ref().and_then(|v| vendor_difference(&t, v)),
                    })
                })
                .collect();
            json!({ "frame": f.number, "sensors": sensors })
        })
        .collect();
    let analyses: Vec<Value> = results
        .iter()
        .map(|(n, r)| json!({ "sensor": n, "analysis": r }))
        .collect();
    json!({
        "file": path.display().to_string(), "format": rec.format, "units": rec.unit.label(),
        "mat": mat.name, "frames": frames, "analysis_units": { "pressure": "kPa", "area": "cm2", "load": "N", "position": "mm" },
        "parts": analyses,
    })
}

fn zone_csv(results: &[(String, Analysis)]) -> String {
    let mut s = String::from("part,zone,name,load_pct,load_n,max_kpa,mean_kpa,contact_area_cm2\n");
    for (_, r) in results {
        for z in &r.zones {
            s += &format!(
                "{},{},{},{:.4},{:.4},{:.4},{:.4},{:.4}\n",
                part_name(r),
                z.zone,
                z.name,
                z.load_pct,
                z.load_n,
                z.max_kpa,
                z.mean_kpa,
                z.contact_area_cm2
            );
        }
    }
    s
}

fn print_tables(path: &Path, rec: &Recording, results: &[(String, Analysis)]) {
    println!(
        "{}: {:?}, {} frame(s), values in {}",
        path.display(),
        rec.format,
        rec.frames.len(),
        rec.unit
    );
    for (name, r) in results {
        let t = &r.totals;
        println!(
            "\n{} ({name}): load {:.1} N, contact {:.1} cm², mean {:.2} kPa, peak {:.2} kPa, symmetry {:.1} %",
            part_name(r),
            t.load_n,
            t.contact_area_cm2,
            t.mean_loaded_kpa,
            t.peak_kpa,
            r.symmetry.index_pct
        );
        println!(
            "{:>4} {:<18} {:>8} {:>9} {:>9} {:>9}",
            "zone", "name", "load %", "max kPa", "mean kPa", "area cm²"
        );
        for z in &r.zones {
            println!(
                "{:>4} {:<18} {:>8.2} {:>9.2} {:>9.2} {:>9.1}",
                z.zone, z.name, z.load_pct, z.max_kpa, z.mean_kpa, z.contact_area_cm2
            );
        }
        let a = &r.assessment;
        println!(
            "Mergl criteria: {} of {} met, discomfort score {:.3}",
            a.passed,
            a.checks.len(),
            a.discomfort_score
        );
        for c in a.checks.iter().filter(|c| !c.pass) {
            println!(
                "  zone {:>2} {:?} = {:.2} outside {:?} by {:.2}",
                c.zone,
                c.quantity,
                c.value,
                (c.range.lo, c.range.hi),
                c.distance
            );
        }
    }
}

fn compare(a: CompareArgs) -> Result<()> {
    let mat = mat_of(&a.opts.mat)?;
    let load = |p: &Path| -> Result<Vec<(String, Analysis)>> {
        analyse_recording(&read_map_file(p, &a.opts, &mat)?, &a.opts)
    };
    let sim = load(&a.sim)?;
    let subjects = a
        .subjects
        .iter()
        .map(|p| load(p))
        .collect::<Result<Vec<_>>>()?;
    let mut out = Vec::new();
    for (i, (_, s)) in sim.iter().enumerate() {
        let group: Vec<_> = subjects
            .iter()
            .filter_map(|sub| sub.get(i))
            .map(|(_, r)| r.zones.clone())
            .collect();
        let Some(c) = correlate(&group, &s.zones) else {
            continue;
        };
        if let Some(dir) = &a.plot_dir {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
            for ext in ["png", "svg"] {
                spider(
                    &dir.join(format!("{}_spider.{ext}", part_name(s))),
                    &from_correlation(&c, part_name(s)),
                )?;
            }
        }
        if !a.json {
            println!(
                "{}: {} of {} parameters correlated ({:.1} %)",
                part_name(s),
                c.correlated,
                c.parameters.len(),
                c.percent
            );
            for p in c.parameters.iter().filter(|p| !p.correlated) {
                println!(
                    "  zone {:>2} {:?}: simulation {:.2} outside subjects' [{:.2}, {:.2}]",
                    p.zone, p.quantity, p.sim, p.min, p.max
                );
            }
        }
        out.push(json!({ "part": part_name(s), "subjects": group.len(), "correlation": c }));
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(
                &json!({ "sim": a.sim.display().to_string(), "parts": out })
            )?
        );
    }
    Ok(())
}
