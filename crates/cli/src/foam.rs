//! `seatlab foam`: foam characterisation (fit a compression test), the graded foam library,
//! and the virtual ISO 3386-1 test. Argument parsing only; the work is in `seatlab-foam`.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use seatlab_fem::SolverParams;
use seatlab_foam::ageing::{Age, ISO3385_DEFAULT_LOSS};
use seatlab_foam::card::FoamCard;
use seatlab_foam::characterise::characterise;
use seatlab_foam::fit::{FitOptions, Poisson};
use seatlab_foam::stability::Range;
use seatlab_foam::testfile::{Specimen, TestData};
use seatlab_foam::virtual_test::{Plates, VirtualTest};
use seatlab_foam::{library, plot, report};

#[derive(Args)]
pub struct FoamArgs {
    #[command(subcommand)]
    command: FoamCommand,
}

#[derive(Subcommand)]
enum FoamCommand {
    /// Fit HYPERFOAM (N = 1, 2, 3) to a uniaxial compression test; write .inp and TOML cards.
    Fit(FitArgs),
    /// List the graded library foams ID01 (softest) … ID12 (hardest).
    List {
        #[arg(long)]
        json: bool,
    },
    /// Show one library foam: card, source, curve table and a curve plot.
    Show {
        /// Library id, e.g. ID07.
        id: String,
        #[command(flatten)]
        age: AgeArgs,
        /// Directory for <ID>.inp, <ID>.toml and <ID>_curve.png/.svg.
        #[arg(long, default_value = ".")]
        out: PathBuf,
    },
    /// Virtual ISO 3386-1 test of a foam (library id or TOML card) with the FE solver.
    Test(TestArgs),
}

#[derive(Args)]
struct AgeArgs {
    /// Foam age: showroom, lifetime (after ISO 3385 fatigue) or a hardness loss like 12%.
    #[arg(long, default_value = "showroom")]
    age: String,
    /// Hardness loss of the ISO 3385 fatigue test used by --age lifetime, in %.
    #[arg(long, default_value_t = 100.0 * ISO3385_DEFAULT_LOSS)]
    iso3385_loss: f64,
}

impl AgeArgs {
    fn age(&self) -> Result<Age> {
        Ok(Age::parse(&self.age, self.iso3385_loss / 100.0)?)
    }
}

#[derive(Args)]
struct FitArgs {
    /// Test file (CSV with a header naming columns and units).
    file: PathBuf,
    /// Fit and write only this order (default: fit 1, 2 and 3 and write the recommended one).
    #[arg(long)]
    order: Option<usize>,
    /// Specimen size in mm (width x depth x height), needed for force/displacement files.
    #[arg(long)]
    specimen: Option<Specimen>,
    /// Cycle to evaluate (ISO 3386-1: the 4th).
    #[arg(long, default_value_t = 4)]
    cycle: usize,
    /// Poisson ratio of the card (the thesis uses 0).
    #[arg(long, default_value_t = 0.0, conflicts_with = "fit_nu")]
    nu: f64,
    /// Fit the Poisson ratio too.
    #[arg(long)]
    fit_nu: bool,
    /// Leave out strains below this (fraction).
    #[arg(long, default_value_t = 0.02)]
    fit_from: f64,
    /// Card name (default: the file stem).
    #[arg(long)]
    name: Option<String>,
    #[command(flatten)]
    age: AgeArgs,
    /// Output directory for <name>.inp, <name>.toml and <name>_fit.png/.svg.
    #[arg(long, default_value = ".")]
    out: PathBuf,
    /// Print one JSON object instead of the tables.
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct TestArgs {
    /// Library id (ID01 … ID12) or a seatlab TOML card file.
    material: String,
    /// Measured test data to overlay (same format as `foam fit`).
    #[arg(long)]
    data: Option<PathBuf>,
    /// Specimen of the data file, for force/displacement data.
    #[arg(long)]
    specimen: Option<Specimen>,
    /// Cycle of the data to overlay.
    #[arg(long, default_value_t = 4)]
    cycle: usize,
    /// Elements along width, depth and height, e.g. 4x4x4.
    #[arg(long, default_value = "4x4x4")]
    mesh: String,
    #[command(flatten)]
    age: AgeArgs,
    /// Output directory for <name>_iso3386.inp and <name>_iso3386.png/.svg.
    #[arg(long, default_value = ".")]
    out: PathBuf,
    /// Friction coefficient of the rigid top plate (thesis: 0.8).
    #[arg(long, default_value_t = 0.8)]
    friction: f64,
    /// Bond the block to the plates instead (plate motion on the top nodes, infinite friction).
    #[arg(long)]
    bonded: bool,
    /// Only write the deck (for ccx or Abaqus; always the bonded variant), do not solve.
    #[arg(long)]
    deck_only: bool,
}

pub fn run(a: FoamArgs) -> Result<()> {
    match a.command {
        FoamCommand::Fit(f) => fit(f),
        FoamCommand::List { json } => {
            let lib = library::library()?;
            if json {
                println!("{}", serde_json::to_string_pretty(&lib)?);
            } else {
                print!("{}", report::library_text(&lib));
            }
            Ok(())
        }
        FoamCommand::Show { id, age, out } => show(&id, &age, &out),
        FoamCommand::Test(t) => test(t),
    }
}

fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
}

fn fit(a: FitArgs) -> Result<()> {
    let data = TestData::read(&a.file, a.specimen)?;
    let opt = FitOptions {
        poisson: if a.fit_nu {
            Poisson::Fitted
        } else {
            Poisson::Fixed(a.nu)
        },
        fit_from: a.fit_from,
    };
    let orders: Vec<usize> = a.order.map_or(vec![1, 2, 3], |n| vec![n]);
    let c = characterise(&data, a.cycle, &orders, &opt, Range::default())?;
    let chosen = match a.order {
        Some(n) => c.fits.iter().find(|f| f.fit.order == n),
        None => c.recommended(),
    };
    let name = a.name.unwrap_or_else(|| {
        a.file
            .file_stem()
            .map_or("FOAM".into(), |s| s.to_string_lossy().to_uppercase())
    });
    std::fs::create_dir_all(&a.out)?;
    plot::render(&report::fit_figure(&c)?, &a.out.join(format!("{name}_fit")))?;
    if let Some(r) = chosen {
        let card = a.age.age()?.apply(&FoamCard {
            name: name.clone(),
            params: r.fit.params.clone(),
            density_kg_m3: None,
            source: format!(
                "fit of {} (cycle {}, N = {}, RMS {:.2} %)",
                a.file.display(),
                a.cycle,
                r.fit.order,
                r.fit.rms_error_percent
            ),
        });
        write(&a.out.join(format!("{name}.inp")), &card.to_inp())?;
        write(&a.out.join(format!("{name}.toml")), &card.to_toml())?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&c)?);
    } else {
        print!("{}", report::characterisation_text(&c));
        match chosen {
            Some(r) => println!(
                "wrote {name}.inp, {name}.toml (N = {}) and {name}_fit.png/.svg in {}",
                r.fit.order,
                a.out.display()
            ),
            None => println!(
                "no card written (no stable fit); figure {name}_fit.png/.svg in {}",
                a.out.display()
            ),
        }
    }
    if chosen.is_some_and(|r| !r.stability.stable) {
        eprintln!(
            "warning: the card of order {} is NOT Drucker-stable over the checked range",
            a.order.unwrap_or(0)
        );
    }
    Ok(())
}

fn show(id: &str, age: &AgeArgs, out: &Path) -> Result<()> {
    let f = library::find(id)?;
    let card = age.age()?.apply(&f.card);
    println!(
        "{} — {} (CV40 {:.2} kPa new, density {:.1} kg/m3)",
        f.id,
        f.application.label(),
        f.cv40_kpa,
        f.density_kg_m3
    );
    println!("source: {}", card.source);
    println!("HYPERFOAM (kPa): {}\n", report::params_text(&card.params));
    println!("strain [%]  stress [kPa]");
    for (e, s) in report::card_curve(&card.params, 0.7)?.iter().step_by(10) {
        println!("{e:>10.0}  {s:>12.3}");
    }
    std::fs::create_dir_all(out)?;
    let series = vec![plot::Series {
        label: card.name.clone(),
        points: report::card_curve(&card.params, 0.7)?,
        style: plot::Style::Line,
        color: 1,
    }];
    let panel = plot::Panel {
        title: format!("{} {} (derived, not measured)", f.id, f.application.label()),
        x_label: "nominal compression strain [%]".into(),
        y_label: "nominal stress [kPa]".into(),
        series,
    };
    plot::render(&[panel], &out.join(format!("{}_curve", card.name)))?;
    write(&out.join(format!("{}.inp", card.name)), &card.to_inp())?;
    write(&out.join(format!("{}.toml", card.name)), &card.to_toml())?;
    println!(
        "\n{}wrote {0}.inp, {0}.toml, {0}_curve.png/.svg in {}",
        card.name,
        out.display()
    );
    Ok(())
}

fn test(a: TestArgs) -> Result<()> {
    let card = if Path::new(&a.material).is_file() {
        let text = std::fs::read_to_string(&a.material)?;
        FoamCard::from_toml(&text, Path::new(&a.material))?
    } else {
        library::find(&a.material)?.card
    };
    let card = a.age.age()?.apply(&card);
    let mesh: Vec<usize> = a
        .mesh
        .split('x')
        .map(str::parse)
        .collect::<Result<_, _>>()
        .with_context(|| format!("--mesh '{}': expected e.g. 4x4x4", a.mesh))?;
    let [nx, ny, nz] = mesh[..] else {
        bail!("--mesh '{}': expected three counts, e.g. 4x4x4", a.mesh)
    };
    if nx * ny * nz == 0 {
        bail!("--mesh '{}': counts must be positive", a.mesh);
    }
    if !(a.friction >= 0.0 && a.friction.is_finite()) {
        bail!("--friction {}: expected a coefficient >= 0", a.friction);
    }
    let plates = if a.bonded {
        Plates::Bonded
    } else {
        Plates::Frictional { mu: a.friction }
    };
    let vt = VirtualTest {
        mesh: [nx, ny, nz],
        plates,
        ..VirtualTest::default()
    };
    std::fs::create_dir_all(&a.out)?;
    let stem = a.out.join(format!("{}_iso3386", card.name));
    write(&stem.with_extension("inp"), &vt.deck(&card)?)?;
    let bonded = VirtualTest {
        plates: Plates::Bonded,
        ..vt
    };
    println!(
        "deck: {} ({}; the .inp writer does not write contact)",
        stem.with_extension("inp").display(),
        bonded.plates.describe()
    );
    if a.deck_only {
        return Ok(());
    }
    let (fe, info) = vt.run(&card, &SolverParams::default())?;
    let data = match &a.data {
        Some(p) => {
            let t = TestData::read(p, a.specimen)?;
            let cycles = seatlab_foam::cycles::split_cycles(&t)?;
            let c = seatlab_foam::cycles::select_cycle(&t, &cycles, a.cycle)?;
            let mut pts: Vec<(f64, f64)> = c
                .loading
                .strain
                .iter()
                .copied()
                .zip(c.loading.stress.iter().copied())
                .collect();
            if let Some(u) = &c.unloading {
                pts.extend(u.strain.iter().copied().zip(u.stress.iter().copied()));
            }
            Some(pts)
        }
        None => None,
    };
    println!("NOTE: {}", vt.plates.describe());
    println!(
        "{} increments, {} Newton iterations",
        fe.strain.len() - 1,
        info.iterations()
    );
    println!("\nstep      strain [%]  FE [kPa]  card [kPa]  diff [%]");
    let mut worst: f64 = 0.0;
    for i in 0..fe.strain.len() {
        let (e, s) = (fe.strain[i], fe.stress_kpa[i]);
        let h = card.params.compression_stress(&[e.max(0.0)])?[0];
        let d = if e >= 0.05 {
            100.0 * (s - h) / h
        } else {
            f64::NAN
        };
        if d.is_finite() {
            worst = worst.max(d.abs());
        }
        println!(
            "{:<8}  {:>10.1}  {:>8.3}  {:>10.3}  {:>8.2}",
            if fe.step[i] == 0 {
                "compress"
            } else {
                "return"
            },
            100.0 * e,
            s,
            h,
            d
        );
    }
    println!("\nlargest FE vs homogeneous card difference (strain >= 5 %): {worst:.3} %");
    plot::render(
        &report::test_figure(
            &card.name,
            &fe,
            &card.params,
            &vt.plates.short(),
            data.as_deref(),
        )?,
        &stem,
    )?;
    println!("figure: {}.png/.svg", stem.display());
    Ok(())
}
