//! Statically determinate shafts: a crankshaft or camshaft cut at every bearing, so that a load
//! between two bearings is carried by those two alone, shared by the lever rule (the two-bearing
//! model of 004: "the load may be calculated as the contribution of only the two cylinders
//! between which the bearing is situated"). A load outside the bearings (an overhung throw or
//! lobe) goes wholly to the nearest bearing.

/// Split a load at axial position `z` between the bearings at `bearings` (strictly increasing,
/// at least one) by the lever rule: `[(bearing index, weight); 2]`, weights summing to 1, the
/// bearing at or before `z` first. Outside the bearings, all goes to the nearest one (the second
/// weight is 0).
pub fn lever_split(bearings: &[f64], z: f64) -> [(usize, f64); 2] {
    let last = bearings.len() - 1;
    if z <= bearings[0] {
        return [(0, 1.0), (0, 0.0)];
    }
    if z >= bearings[last] {
        return [(last, 1.0), (last, 0.0)];
    }
    let j = bearings.windows(2).position(|w| z >= w[0] && z < w[1]).unwrap_or(last - 1);
    let w_next = (z - bearings[j]) / (bearings[j + 1] - bearings[j]);
    [(j, 1.0 - w_next), (j + 1, w_next)]
}

#[cfg(test)]
mod tests {
    use super::lever_split;

    #[test]
    fn lever_rule_between_bearings_and_nearest_bearing_outside() {
        let bearings = [0.0, 1.0, 3.0];
        assert_eq!(lever_split(&bearings, 0.5), [(0, 0.5), (1, 0.5)]);
        assert_eq!(lever_split(&bearings, 2.5), [(1, 0.25), (2, 0.75)]);
        // On a bearing: all on it.
        assert_eq!(lever_split(&bearings, 1.0), [(1, 1.0), (2, 0.0)]);
        assert_eq!(lever_split(&bearings, 0.0), [(0, 1.0), (0, 0.0)]);
        // Overhung on either side, and a single bearing.
        assert_eq!(lever_split(&bearings, 4.0), [(2, 1.0), (2, 0.0)]);
        assert_eq!(lever_split(&bearings, -1.0), [(0, 1.0), (0, 0.0)]);
        assert_eq!(lever_split(&[0.0], 4.0), [(0, 1.0), (0, 0.0)]);
    }

    #[test]
    fn shares_sum_to_one_and_balance_the_moment() {
        let bearings = [0.0, 0.1, 0.25, 0.3];
        for k in 0..=60 {
            let z = -0.05 + 0.4 * k as f64 / 60.0;
            let [(i, a), (j, b)] = lever_split(&bearings, z);
            assert!((a + b - 1.0).abs() < 1e-15, "{z}");
            assert!(a >= 0.0 && b >= 0.0);
            if z > bearings[0] && z < bearings[3] {
                // The shares put the load's moment about z to zero.
                assert!((a * (bearings[i] - z) + b * (bearings[j] - z)).abs() < 1e-15, "{z}");
            }
        }
    }
}
