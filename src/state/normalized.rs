//! Integer → float colour components (table 2.9), for glColor*, glSecondaryColor*, integer
//! glLight/glMaterial parameters and normalized vertex arrays.

/// A component converted to float: the largest positive value maps to 1.0 and (for signed
/// types) the most negative to −1.0.
pub trait ColorComponent: Copy {
    fn to_unit(self) -> f32;
}

impl ColorComponent for i8 {
    fn to_unit(self) -> f32 {
        (2.0 * self as f32 + 1.0) / 255.0
    }
}
impl ColorComponent for u8 {
    fn to_unit(self) -> f32 {
        self as f32 / 255.0
    }
}
impl ColorComponent for i16 {
    fn to_unit(self) -> f32 {
        (2.0 * self as f32 + 1.0) / 65535.0
    }
}
impl ColorComponent for u16 {
    fn to_unit(self) -> f32 {
        self as f32 / 65535.0
    }
}
impl ColorComponent for i32 {
    fn to_unit(self) -> f32 {
        ((2.0 * self as f64 + 1.0) / 4294967295.0) as f32
    }
}
impl ColorComponent for u32 {
    fn to_unit(self) -> f32 {
        (self as f64 / 4294967295.0) as f32
    }
}
impl ColorComponent for f32 {
    fn to_unit(self) -> f32 {
        self
    }
}
impl ColorComponent for f64 {
    fn to_unit(self) -> f32 {
        self as f32
    }
}
