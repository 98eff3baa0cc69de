//! The xorshift sequences the unit tests draw their pseudo-random inputs from (test builds
//! only): fixed seeds, so every run tests the same values.

/// Marsaglia's 64-bit xorshift (13, 7, 17): each call returns the next state.
pub fn xorshift64(mut seed: u64) -> impl FnMut() -> u64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    }
}

/// Marsaglia's 32-bit xorshift (13, 17, 5): each call returns the next state.
pub fn xorshift32(mut seed: u32) -> impl FnMut() -> u32 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        seed
    }
}
