//! Measurements asked for far outside the domain end at once (they used to step for ever).

mod common;

use common::Box2d;

#[test]
fn free_surface_far_outside_the_domain_is_dry_and_quick() {
    let d = 0.3;
    let (mut engine, _) = Box2d {
        length: 0.6,
        height: 0.45,
        fill_x: 0.6,
        fill_z: d,
        dp: d / 15.0,
        layers: 3,
        c0: 20.0 * (9.81 * d).sqrt(),
    }
    .build(1);
    let t0 = std::time::Instant::now();
    let far = engine
        .free_surface(&[-2.18e16, 0.3], &[-1.6e112, -1.6e112], 0.2 + d)
        .expect("finite inputs");
    assert!(far[0].is_nan(), "no water at x = -2e16: {}", far[0]);
    // The clipped search still finds the still-water surface. On the initial lattice the 0.5
    // contour of the fluid fraction sits at the top cells' upper edge, z = d, up to the
    // kernel sums' lattice error: measured 1.7e-5 m = 0.001 dp at this commit; bound 0.05 dp.
    // A contour at fraction 0.3 instead of 0.5 reads 0.37 dp high (the old bound, 0.1 d =
    // 1.5 dp, passed it, and the top particles' centres, dp/2 low, too).
    let dp = d / 15.0;
    assert!(
        (far[1] - d).abs() < 0.05 * dp,
        "surface at {} m, water depth {d} m",
        far[1]
    );
    let huge = engine
        .free_surface(&[0.3], &[0.0], 1e300)
        .expect("finite inputs");
    assert!((huge[0] - d).abs() < 0.05 * dp, "surface at {} m", huge[0]);
    assert!(t0.elapsed().as_secs_f64() < 5.0);
}
