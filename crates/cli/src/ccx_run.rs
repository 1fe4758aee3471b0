//! Running CalculiX `ccx` for the benchmarks (`seatlab bench ccx`, `seatlab bench contact`)
//! and reading what it leaves behind: the converged increments of `job.sta` and the peak
//! memory that `/usr/bin/time -v` reports (for a run killed at its limit, which takes
//! `/usr/bin/time` with it, the peak read from `/proc` just before the kill).
//!
//! A run may be given a wall-time limit: ccx crawls on some contact decks for hours
//! (`verification/ccx/contact/README.md`), and a benchmark that waits forever measures
//! nothing. At the limit the whole process group (`/usr/bin/time` and ccx) is killed and
//! the run is reported as stopped, with the step time ccx had reached, so that the caller
//! can quote a bound instead of a ratio. A run that ccx ends itself with an `*ERROR` (on a
//! contact deck: "increment size smaller than minimum" when it cannot converge the first
//! touch) is reported as failed, with ccx's message: for a benchmark that is an outcome,
//! and the caller decides whether it needs ccx's answer ([`CcxRun::or_failure`]).

use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context, bail};

/// How to run ccx.
#[derive(Clone, Copy, Debug)]
pub struct CcxLaunch {
    /// Threads in every phase (`OMP_NUM_THREADS`, `CCX_NPROC_STIFFNESS`,
    /// `CCX_NPROC_EQUATION_SOLVER`, `CCX_NPROC_RESULTS`; `shared/reference/calculix-facts.md`).
    pub threads: usize,
    /// Kill the run after this wall time (None: wait for ccx to finish).
    pub limit: Option<Duration>,
}

/// How a ccx run ended.
#[derive(Clone, Debug, PartialEq)]
pub enum CcxEnd {
    /// ccx exited normally.
    Finished,
    /// Killed at [`CcxLaunch::limit`].
    Stopped,
    /// ccx ended itself with a non-zero exit or an `*ERROR` in its log: its exit status,
    /// the run directory and ccx's message.
    Failed(String),
}

/// A ccx run: wall time from spawn to exit (or to the kill), its log (`dir/ccx.log`), how
/// it ended and its peak memory in MiB when known.
pub struct CcxRun {
    pub wall_s: f64,
    pub log: String,
    pub end: CcxEnd,
    pub peak_mib: Option<f64>,
}

impl CcxRun {
    /// The run, or its failure as an error (for callers that need ccx's answer).
    pub fn or_failure(self) -> anyhow::Result<Self> {
        match &self.end {
            CcxEnd::Failed(why) => bail!("ccx failed {why}"),
            _ => Ok(self),
        }
    }
}

/// Runs `ccx -i <job>` in `dir`, under `/usr/bin/time -v` when present (peak memory in
/// `dir/time.txt`, see [`parse_time_v`]). A run that cannot be started is an error; how a
/// started run ended is in [`CcxRun::end`].
pub fn launch_ccx(ccx: &Path, dir: &Path, job: &str, how: CcxLaunch) -> anyhow::Result<CcxRun> {
    let time_v = Path::new("/usr/bin/time");
    // Absolute: the child runs in `dir`, where a relative `dir/time.txt` would not exist.
    let time_txt = std::path::absolute(dir.join("time.txt"))?;
    let mut cmd = if time_v.exists() {
        let mut c = Command::new(time_v);
        c.arg("-v").arg("-o").arg(&time_txt).arg(ccx);
        c
    } else {
        Command::new(ccx)
    };
    cmd.args(["-i", job]).current_dir(dir);
    let threads = how.threads.max(1).to_string();
    for v in [
        "OMP_NUM_THREADS",
        "CCX_NPROC_STIFFNESS",
        "CCX_NPROC_EQUATION_SOLVER",
        "CCX_NPROC_RESULTS",
    ] {
        cmd.env(v, &threads);
    }
    let log = std::fs::File::create(dir.join("ccx.log"))?;
    cmd.stdout(log.try_clone()?).stderr(log);
    // Its own process group, so that a kill at the limit reaches ccx under /usr/bin/time.
    cmd.stdin(Stdio::null()).process_group(0);
    let t0 = Instant::now();
    let mut child = cmd.spawn().with_context(|| {
        format!(
            "cannot run {} (apt-get install calculix-ccx)",
            ccx.display()
        )
    })?;
    // No status: killed at the limit, with the peak memory read just before the kill.
    let (status, peak_at_kill) = loop {
        if let Some(s) = child.try_wait()? {
            break (Some(s), None);
        }
        if how.limit.is_some_and(|l| t0.elapsed() >= l) {
            let peak = peak_rss_mib(child.id());
            // SAFETY: killpg only sends a signal to the group this function created; std has
            // no process-group kill (Child::kill reaches /usr/bin/time alone).
            unsafe { libc::killpg(child.id() as libc::pid_t, libc::SIGKILL) };
            child.wait()?;
            break (None, peak);
        }
        let poll = Duration::from_millis(200);
        let left = how.limit.map_or(poll, |l| l.saturating_sub(t0.elapsed()));
        std::thread::sleep(poll.min(left));
    };
    let wall_s = t0.elapsed().as_secs_f64();
    let log = std::fs::read_to_string(dir.join("ccx.log"))?;
    let Some(status) = status else {
        return Ok(CcxRun {
            wall_s,
            log,
            end: CcxEnd::Stopped,
            peak_mib: peak_at_kill,
        });
    };
    let peak_mib = std::fs::read_to_string(&time_txt)
        .ok()
        .and_then(|t| parse_time_v(&t));
    let end = if !status.success() || log.contains("*ERROR") {
        let err: Vec<&str> = log
            .lines()
            .skip_while(|l| !l.contains("*ERROR"))
            .take(4)
            .collect();
        let said = if err.is_empty() {
            let lines: Vec<&str> = log.lines().collect();
            one_line(&lines[lines.len().saturating_sub(10)..])
        } else {
            one_line(&err)
        };
        CcxEnd::Failed(format!("({status}) in {}: {said}", dir.display()))
    } else {
        CcxEnd::Finished
    };
    Ok(CcxRun {
        wall_s,
        log,
        end,
        peak_mib,
    })
}

/// The largest peak resident set (`VmHWM` of `/proc/PID/status`) of a process and its
/// descendants (`/proc/PID/task/PID/children`), in MiB: under `/usr/bin/time` the process
/// is `time` and the peak is ccx's. None when `/proc` does not tell.
fn peak_rss_mib(pid: u32) -> Option<f64> {
    let own = seatlab_fem::bench::process_peak_memory_mib(&pid.to_string());
    let children =
        std::fs::read_to_string(format!("/proc/{pid}/task/{pid}/children")).unwrap_or_default();
    children
        .split_whitespace()
        .filter_map(|c| peak_rss_mib(c.parse().ok()?))
        .chain(own)
        .reduce(f64::max)
}

/// ccx's message lines as one line of a report: trimmed, blank ones dropped, joined by "; ".
fn one_line(lines: &[&str]) -> String {
    let kept: Vec<&str> = lines
        .iter()
        .map(|l| l.trim())
        .filter(|l| !l.is_empty())
        .collect();
    kept.join("; ")
}

/// The converged increments of a ccx `.sta` file: data rows are
/// `STEP INC ATT ITRS TOT-TIME STEP-TIME INC-TIME` (one per converged increment).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sta {
    pub increments: usize,
    pub iterations: usize,
    /// Total time of the last converged increment (0 before the first).
    pub total_time: f64,
}

/// Reads the rows of a `.sta` file (see [`Sta`]).
pub fn parse_sta(text: &str) -> Sta {
    let mut sta = Sta::default();
    for line in text.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() >= 7
            && f[..4].iter().all(|s| s.parse::<usize>().is_ok())
            && f[4..7].iter().all(|s| s.parse::<f64>().is_ok())
        {
            sta.increments += 1;
            sta.iterations += f[3].parse::<usize>().unwrap_or(0);
            sta.total_time = f[4].parse().unwrap_or(sta.total_time);
        }
    }
    sta
}

/// "Maximum resident set size (kbytes): N" of `/usr/bin/time -v`, in MiB.
pub fn parse_time_v(text: &str) -> Option<f64> {
    let line = text
        .lines()
        .find(|l| l.contains("Maximum resident set size"))?;
    let kb: f64 = line.rsplit(':').next()?.trim().parse().ok()?;
    Some(kb / 1024.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sta_rows_are_counted() {
        let sta = " SUMMARY OF JOB INFORMATION\n  STEP      INC     ATT   ITRS     TOT TIME     STEP TIME           INC TIME\n   1        1      1      4   0.250000E+00   0.250000E+00   0.250000E+00\n   1        2      1      5   0.500000E+00   0.500000E+00   0.250000E+00\n";
        let s = parse_sta(sta);
        assert_eq!((s.increments, s.iterations), (2, 9));
        assert_eq!(s.total_time, 0.5);
    }

    #[test]
    fn time_v_peak_memory() {
        let t = "\tMaximum resident set size (kbytes): 20480\n";
        assert_eq!(parse_time_v(t), Some(20.0));
    }

    /// A run that outlives its limit is killed with its whole process group (here
    /// `/usr/bin/time` and a script standing in for ccx, which records its pid and sleeps)
    /// and reported as stopped rather than failed.
    #[test]
    fn a_run_past_its_limit_is_stopped_with_its_children() {
        let dir = std::env::temp_dir().join(format!("seatlab-ccx-limit-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let script = dir.join("fake-ccx");
        std::fs::write(&script, "#!/bin/sh\necho $$ > pid\nexec sleep 30\n").unwrap();
        std::fs::set_permissions(&script, std::os::unix::fs::PermissionsExt::from_mode(0o755))
            .unwrap();
        let how = CcxLaunch {
            threads: 1,
            limit: Some(Duration::from_millis(500)),
        };
        let run = launch_ccx(&script, &dir, "job", how).unwrap();
        assert_eq!(run.end, CcxEnd::Stopped);
        assert!(
            run.peak_mib.is_some_and(|m| m > 0.0),
            "the peak memory of a killed run is read before the kill: {:?}",
            run.peak_mib
        );
        assert!(run.wall_s < 10.0, "killed at the limit, not after sleep 30");
        let pid = std::fs::read_to_string(dir.join("pid")).unwrap();
        let status = format!("/proc/{}/status", pid.trim());
        let alive = || {
            std::fs::read_to_string(&status).is_ok_and(|s| {
                !s.lines()
                    .any(|l| l.starts_with("State:") && l.contains('Z'))
            })
        };
        let t0 = Instant::now();
        while alive() && t0.elapsed() < Duration::from_secs(5) {
            std::thread::sleep(Duration::from_millis(50));
        }
        assert!(!alive(), "the stand-in for ccx survived the kill");
        std::fs::remove_dir_all(&dir).ok();
    }

    /// A run that ccx ends itself with an `*ERROR` (here a script printing the message ccx
    /// prints when it cannot converge an increment, with ccx's exit status) is reported as
    /// failed with that message, and is an error only for a caller that asks for one.
    #[test]
    fn a_run_that_fails_by_itself_is_reported_with_its_message() {
        let dir = std::env::temp_dir().join(format!("seatlab-ccx-fail-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let script = dir.join("fake-ccx");
        let body = "#!/bin/sh\necho ' STEP 1'\necho ' *ERROR: increment size smaller than minimum'\necho ' best solution and residuals are in the frd file'\nexit 201\n";
        std::fs::write(&script, body).unwrap();
        std::fs::set_permissions(&script, std::os::unix::fs::PermissionsExt::from_mode(0o755))
            .unwrap();
        let how = CcxLaunch {
            threads: 1,
            limit: None,
        };
        let run = launch_ccx(&script, &dir, "job", how).unwrap();
        let CcxEnd::Failed(why) = &run.end else {
            panic!("reported as {:?}", run.end);
        };
        assert!(why.contains("201"), "{why}");
        assert!(why.contains("increment size smaller than minimum"), "{why}");
        assert!(
            why.contains("minimum; best solution"),
            "ccx's two lines as one report line: {why}"
        );
        let err = run
            .or_failure()
            .err()
            .expect("a failed run is an error on request");
        assert!(err.to_string().contains("smaller than minimum"), "{err}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
