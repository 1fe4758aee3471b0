//! Fuzz target: every reader (auto-detected and each layout forced) must return Ok or a
//! ReadError for any bytes, never panic; an accepted recording must give finite totals.
#![no_main]

use libfuzzer_sys::fuzz_target;
use seatlab_comfort::read::{Format, ReadOptions, read_as, read_bytes};

fuzz_target!(|data: &[u8]| {
    let opts = ReadOptions::default();
    if let Ok(rec) = read_bytes(data, &opts) {
        for f in &rec.frames {
            for s in &f.sensors {
                let t = s.map.totals();
                assert!(t.load_n.is_finite() && t.load_n >= 0.0);
            }
        }
        let _ = rec.window_mean(None);
    }
    if let Ok(text) = std::str::from_utf8(data) {
        for fmt in [Format::CsvMatrix, Format::XsensorX3, Format::Tekscan] {
            let _ = read_as(fmt, text, &opts);
        }
    }
});
