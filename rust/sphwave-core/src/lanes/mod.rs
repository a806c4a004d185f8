//! A minimal SIMD-width abstraction for the pair loops: the same arithmetic written once,
//! run on one `f64`, on four `f64` in plain code, or (inside the force pass, on CPUs that
//! have it) on one AVX2 register. Every operation is a correctly rounded IEEE one and no
//! multiply-add is ever fused, so all widths give the same bits.

use std::ops::{Add, Div, Mul, Sub};

#[cfg(target_arch = "x86_64")]
pub(crate) mod avx2;

/// Lane-wise f64 arithmetic.
pub trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// Every lane set to `x`.
    fn splat(x: f64) -> Self;
    /// Square root of every lane.
    fn sqrt(self) -> Self;
    /// Absolute value of every lane.
    fn abs(self) -> Self;
    /// Lane-wise `if self < other { a } else { b }` (false for NaN, as in scalar code).
    fn lt_select(self, other: Self, a: Self, b: Self) -> Self;
}

impl Lanes for f64 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn lt_select(self, other: Self, a: Self, b: Self) -> Self {
        if self < other {
            a
        } else {
            b
        }
    }
}

/// Four lanes in plain code (what the baseline build runs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct F4(pub [f64; 4]);

impl F4 {
    /// Lanes from a function of the lane index.
    #[inline(always)]
    pub fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        F4(std::array::from_fn(f))
    }
}

macro_rules! f4_op {
    ($tr:ident, $m:ident, $op:tt) => {
        impl $tr for F4 {
            type Output = F4;
            #[inline(always)]
            fn $m(self, o: F4) -> F4 {
                F4([
                    self.0[0] $op o.0[0],
                    self.0[1] $op o.0[1],
                    self.0[2] $op o.0[2],
                    self.0[3] $op o.0[3],
                ])
            }
        }
    };
}
f4_op!(Add, add, +);
f4_op!(Sub, sub, -);
f4_op!(Mul, mul, *);
f4_op!(Div, div, /);

impl Lanes for F4 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        F4([x; 4])
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F4(self.0.map(f64::sqrt))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F4(self.0.map(f64::abs))
    }
    #[inline(always)]
    fn lt_select(self, other: Self, a: Self, b: Self) -> Self {
        F4(std::array::from_fn(|k| {
            if self.0[k] < other.0[k] {
                a.0[k]
            } else {
                b.0[k]
            }
        }))
    }
}
