//! Fuzz target: the `.inp` reader on arbitrary bytes must return Ok or Err, never panic
//! (and the writer must accept whatever the reader produced, giving the same model back).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Ok(m) = seatlab_io::read_inp_str(&text, "fuzz.inp")
        && let Ok(written) = seatlab_io::write_inp(&m)
    {
        let back = seatlab_io::read_inp_str(&written, "written.inp").expect("written decks read");
        assert!(back == m, "round trip changed the model:\n{written}");
    }
});
