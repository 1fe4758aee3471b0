//! The readers never panic: random bytes and randomly mutated fixture files (byte flips,
//! truncations, inserted separators/quotes/digits/newlines) must give `Ok` or a `ReadError`.
//! The cargo-fuzz target `crates/comfort/fuzz` explores the same entry point further.

use seatlab_comfort::read::{ReadOptions, read_bytes};

/// xorshift64* (Marsaglia 2003; Vigna 2016) — a small deterministic generator.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

#[test]
fn random_and_mutated_inputs_do_not_panic() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let seeds: Vec<Vec<u8>> = [
        "xsensor_two_sensors.txt",
        "xsensor_decimal_comma.csv",
        "tekscan.asf",
        "matrix_semicolon.csv",
    ]
    .iter()
    .map(|f| std::fs::read(dir.join(f)).unwrap())
    .collect();
    let alphabet = b"0123456789.,;:\t \"\n\r-eE+@#*ABFSRrowsframe\xef\xbb\xbf";
    let mut rng = Rng(0x5ea7_1ab5_c0ff_ee01);
    let opts = ReadOptions::default();
    let mut errors = 0;
    for round in 0..3000 {
        let mut input = if round % 5 == 0 {
            (0..rng.below(400))
                .map(|_| alphabet[rng.below(alphabet.len())])
                .collect()
        } else {
            seeds[round % seeds.len()].clone()
        };
        for _ in 0..1 + rng.below(6) {
            if input.is_empty() {
                break;
            }
            let at = rng.below(input.len());
            match rng.below(4) {
                0 => input[at] = alphabet[rng.below(alphabet.len())],
                1 => input.truncate(at),
                2 => input.insert(at, alphabet[rng.below(alphabet.len())]),
                _ => {
                    let end = (at + rng.below(200)).min(input.len());
                    let chunk = input[at..end].to_vec();
                    let to = rng.below(input.len());
                    input.splice(to..to, chunk);
                }
            }
        }
        if read_bytes(&input, &opts).is_err() {
            errors += 1;
        }
    }
    // most mutations break the layout: the readers must have said so rather than guessed
    assert!(
        errors > 1000,
        "only {errors} of 3000 mutated inputs were rejected"
    );
}
