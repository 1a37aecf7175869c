//! Contact tables as files (`contact::table_file`): bit-identical round
//! trips on the benchmark and the worn profile pairs, a partner's coned-wheel
//! table against the closed forms of docs/EQUATIONS.md §1, every refusal of the reader
//! with the line, column and limit it names, both fingerprints against the
//! documented SHA-256 computed here with sha2, a stated fingerprint refusing
//! any number changed by one ulp, and `railfmu geometry --table-out` against
//! its own `--json` rows and, bit for bit, the table the nonlinear model
//! builds from the same profiles.

#[path = "data_common/mod.rs"]
mod data_common;

use railfmu::contact::geometry::{SECONDARY_MAX_GAP, WheelsetGeometry};
use railfmu::contact::profile::Profile;
use railfmu::contact::read::read_profile;
use railfmu::contact::setup::{ContactSetup, WheelSpacing};
use railfmu::contact::table::{ContactPoint, ContactTable, Side, TableOptions, TableRow};
use railfmu::contact::table_file::{self, Provenance, TableFileError};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;

// ---------------------------------------------------------------------------
// Helpers

fn profile(name: &str) -> Profile {
    read_profile(&data_common::profile(name), None).unwrap()
}

/// The Manchester benchmark set-up: UIC60 file already inclined, standard gauge.
fn benchmark_setup() -> ContactSetup {
    ContactSetup { rail_rotation: 0.0, ..ContactSetup::default() }
}

/// The coach's table: S1002 on UIC60, ±12 mm in 0.05 mm steps (built once).
fn coach_table() -> ContactTable {
    static TABLE: std::sync::OnceLock<ContactTable> = std::sync::OnceLock::new();
    TABLE
        .get_or_init(|| {
            let g =
                WheelsetGeometry::symmetric(&profile("MBench_S1002_v3.prw"), &profile("MBench_UIC60_v3.prr"), &benchmark_setup()).unwrap();
            ContactTable::build(&g, &TableOptions { ymax: 0.012, step: 5e-5 }).unwrap()
        })
        .clone()
}

/// CONTACT's set-up for the heavy-haul pair (as in contact_worn_profiles.rs).
fn heavy_haul_setup() -> ContactSetup {
    ContactSetup {
        gauge: 1.4351,
        gauge_depth: 0.015875,
        rail_rotation: 0.0,
        wheel_spacing: WheelSpacing::BackToBack { distance: 1.3474, flange_back_y: -0.070 },
        nominal_radius: 0.444,
        ..ContactSetup::default()
    }
}

fn worn_table() -> ContactTable {
    let wheel = profile("worn_high_mileage.prw").shifted(-0.070, 0.0);
    let g = WheelsetGeometry::symmetric(&wheel, &profile("site_b_hr.prr"), &heavy_haul_setup()).unwrap();
    ContactTable::build(&g, &TableOptions { ymax: 0.018, step: 1e-4 }).unwrap()
}

fn to_text(table: &ContactTable, provenance: Option<&Provenance>) -> String {
    let mut out = Vec::new();
    table_file::write(&mut out, table, provenance).unwrap();
    String::from_utf8(out).unwrap()
}

fn from_text(text: &str) -> Result<ContactTable, TableFileError> {
    table_file::read(text.as_bytes()).map(|(t, _)| t)
}

/// The refusal's message (the reading must fail).
fn refusal(text: &str) -> String {
    match table_file::read(text.as_bytes()) {
        Ok(_) => panic!("accepted:\n{}", &text[..text.len().min(2000)]),
        Err(e) => e.to_string(),
    }
}

fn assert_names(message: &str, parts: &[&str]) {
    for p in parts {
        assert!(message.contains(p), "`{p}` not in: {message}");
    }
}

/// Bitwise comparison of two values through their Debug text (f64's Debug
/// is the shortest round-trip form, and tells −0 from +0).
fn same_bits<T: std::fmt::Debug>(a: &T, b: &T) -> bool {
    format!("{a:?}") == format!("{b:?}")
}

/// Every node, points between nodes at irregular fractions, and beyond
/// both ends by up to 1 mm more than the range.
fn sweep(table: &ContactTable) -> Vec<f64> {
    let ymax = table.ymax();
    let n = table.rows.len();
    let mut ys: Vec<f64> = table.rows.iter().map(|r| r.y).collect();
    ys.extend((0..n).map(|i| table.y0 + i as f64 * table.step));
    let span = 2.0 * (ymax + 1e-3);
    ys.extend((0..=20_011).map(|k| -(ymax + 1e-3) + span * k as f64 / 20_011.0));
    ys.extend([ymax + 1e-3, -(ymax + 1e-3), 0.0, -0.0, f64::NAN, f64::INFINITY]);
    ys
}

fn assert_bit_identical(a: &ContactTable, b: &ContactTable) {
    assert!(same_bits(&a.y0, &b.y0) && same_bits(&a.step, &b.step), "grid {} {} vs {} {}", a.y0, a.step, b.y0, b.step);
    assert!(same_bits(&a.axle_height, &b.axle_height));
    assert!(same_bits(&a.jumps, &b.jumps), "jumps differ");
    assert_eq!(a.points.len(), b.points.len());
    // Every field of every row and point, the Hertz shapes included.
    assert_eq!(a.rows.len(), b.rows.len());
    for (i, (ra, rb)) in a.rows.iter().zip(&b.rows).enumerate() {
        assert!(same_bits(ra, rb), "row {i} differs:\n{ra:?}\n{rb:?}");
    }
    for (i, (pa, pb)) in a.points.iter().zip(&b.points).enumerate() {
        assert!(same_bits(pa, pb), "points of row {i} differ:\n{pa:?}\n{pb:?}");
    }
    for y in sweep(a) {
        assert!(same_bits(&a.eval(y), &b.eval(y)), "eval({y}) differs:\n{:?}\n{:?}", a.eval(y), b.eval(y));
        assert!(same_bits(&a.eval_points(y), &b.eval_points(y)), "eval_points({y}) differs");
    }
}

// ---------------------------------------------------------------------------
// Round trips

#[test]
fn coach_table_round_trips_bit_identically() {
    let table = coach_table();
    assert_eq!(table.rows.len(), 481);
    assert!(table.jumps.len() >= 6, "the benchmark pair has jumps to carry: {}", table.jumps.len());
    let wheel = std::fs::read(data_common::profile("MBench_S1002_v3.prw")).unwrap();
    let rail = std::fs::read(data_common::profile("MBench_UIC60_v3.prr")).unwrap();
    let options = TableOptions { ymax: 0.012, step: 5e-5 };
    let prov =
        Provenance::new(Path::new("MBench_S1002_v3.prw"), &wheel, Path::new("MBench_UIC60_v3.prr"), &rail, &benchmark_setup(), &options);
    let dir = scratch("coach");
    let path = dir.join("coach.csv");
    let t0 = std::time::Instant::now();
    table_file::write_path(&path, &table, Some(&prov)).unwrap();
    let t_write = t0.elapsed();
    let t0 = std::time::Instant::now();
    let (back, meta) = table_file::read_path(&path).unwrap();
    let t_read = t0.elapsed();
    let bytes = std::fs::metadata(&path).unwrap().len();
    // Timings are printed for the record, never asserted.
    println!("coach table ±12 mm / 0.05 mm: {} rows, {bytes} bytes, write {t_write:?}, read {t_read:?}", table.rows.len());
    assert_bit_identical(&table, &back);
    // The stated content fingerprint is the table's, before and after.
    assert_eq!(meta.fingerprint.as_deref(), Some(table_file::fingerprint(&table).as_str()));
    assert_eq!(table_file::fingerprint(&back), table_file::fingerprint(&table));
    // The provenance comes back whole and checks against the profiles.
    let p = meta.provenance.as_ref().unwrap();
    assert_eq!(p.source_fingerprint, prov.source_fingerprint);
    assert_eq!((p.options, p.setup.gauge, p.setup.rail_rotation), (options, 1.435, 0.0));
    assert_eq!(p.setup.wheel_spacing.tape_circle_offset(), benchmark_setup().wheel_spacing.tape_circle_offset());
    p.check(&wheel, &rail).unwrap();
    // Writing the read table again gives the same bytes.
    assert_eq!(to_text(&back, meta.provenance.as_ref()), std::fs::read_to_string(&path).unwrap());
}

#[test]
fn worn_table_round_trips_bit_identically() {
    let table = worn_table();
    let back = from_text(&to_text(&table, None)).unwrap();
    assert_bit_identical(&table, &back);
    // The heavy-haul pair reaches two-point contact at its flange root: the
    // second points are real (gap below the "no point" value) somewhere.
    assert!(table.points.iter().any(|p| p[0].flange.gap < SECONDARY_MAX_GAP && p[0].tread.gap < SECONDARY_MAX_GAP));
}

#[test]
fn one_point_table_round_trips_and_repeats_the_rigid_point() {
    // A table without point pairs (as a partner's one-point table reads).
    let mut table = coach_table();
    table.points.clear();
    let text = to_text(&table, None);
    assert!(!text.contains("gap_tread_left"));
    let back = from_text(&text).unwrap();
    assert!(back.points.is_empty());
    assert_bit_identical(&table, &back);
    let [left, _] = back.eval_points(0.003);
    let row = back.eval(0.003).row;
    assert_eq!((left.tread.gap, left.flange.gap), (0.0, SECONDARY_MAX_GAP));
    assert_eq!((left.tread.r, left.tread.delta, left.tread.wheel_y), (row.r_left, row.delta_left, row.wheel_y_left));
}

// ---------------------------------------------------------------------------
// A partner's table of a coned wheel

/// Coned wheelset of docs/EQUATIONS.md §1: r = r0 ± λy, δ = δ0 ± εy/l with δ0 = λ and
/// ε = λ/(1 − r0λ/l) (eq 2.3.26), roll φ = φ_y·y with φ_y = δ0/(l − r0δ0),
/// on rails of crown radius 0.3 m.
struct Cone {
    r0: f64,
    lambda: f64,
    l: f64,
}

const CROWN: f64 = 1.0 / 0.3;

impl Cone {
    fn epsilon(&self) -> f64 {
        self.lambda / (1.0 - self.r0 * self.lambda / self.l)
    }
    fn roll_slope(&self) -> f64 {
        self.lambda / (self.l - self.r0 * self.lambda)
    }
    /// (r_left, r_right, δ_left, δ_right, φ) at y.
    fn at(&self, y: f64) -> (f64, f64, f64, f64, f64) {
        let d = self.epsilon() * y / self.l;
        (self.r0 + self.lambda * y, self.r0 - self.lambda * y, self.lambda + d, self.lambda - d, self.roll_slope() * y)
    }
    /// The partner's file: columns in an order of its own, no optional
    /// columns, the axle positions from `tape_circle_offset`.
    fn file(&self, n: usize, step: f64, extra: &str) -> String {
        let mut s = String::from("# railfmu contact table, format 1\n# from a partner's program: coned wheel 1:20\n");
        s.push_str(&format!("# tape_circle_offset = {}\n{extra}", self.l));
        s.push_str("roll, curvature_rail_right, y, delta_right, r_left, curvature_wheel_left, delta_left, r_right, curvature_rail_left, curvature_wheel_right\n");
        let half = (n / 2) as f64;
        for i in 0..n {
            let y = (i as f64 - half) * step;
            let (rl, rr, dl, dr, phi) = self.at(y);
            s.push_str(&format!("{phi:e}, {CROWN}, {y:.9}, {dr}, {rl}, 0, {dl}, {rr}, {CROWN}, 0\n"));
        }
        s
    }
}

#[test]
fn partner_coned_table_evaluates_to_the_closed_forms_between_nodes() {
    let cone = Cone { r0: 0.45, lambda: 0.05, l: 0.75 };
    let (n, step) = (41, 5e-4);
    let table = from_text(&cone.file(n, step, "")).unwrap();
    assert_eq!(table.rows.len(), n);
    assert!((table.y0 + 0.010).abs() < 1e-15 && (table.step - step).abs() < 1e-15, "grid {} {}", table.y0, table.step);
    for k in 0..400 {
        // Between nodes (fractions 0.37 and 0.81 of a step, and more).
        let y = -0.0099 + 0.0198 * k as f64 / 399.0 + 0.37 * step * ((k % 3) as f64 - 1.0) * 0.5;
        let (rl, rr, dl, dr, phi) = cone.at(y);
        let s = table.eval(y);
        let r = s.row;
        let close = |a: f64, b: f64, what: &str| assert!((a - b).abs() < 1e-12, "{what} at y = {y}: {a} vs {b}");
        close(r.r_left, rl, "r_left");
        close(r.r_right, rr, "r_right");
        close(r.delta_left, dl, "delta_left");
        close(r.delta_right, dr, "delta_right");
        close(r.roll, phi, "roll");
        // Derived columns: δ_wheel = δ ∓ φ, axle positions ±l, z from the
        // mean radius (constant for a cone: zero), the slopes of docs/EQUATIONS.md §1.
        close(r.delta_wheel_left, dl - phi, "delta_wheel_left");
        close(r.delta_wheel_right, dr + phi, "delta_wheel_right");
        close(r.axle_y_left, cone.l, "axle_y_left");
        close(r.axle_y_right, cone.l, "axle_y_right");
        close(r.z, 0.0, "z");
        assert!((s.roll_slope - cone.roll_slope()).abs() < 1e-10, "dφ/dy at {y}");
        assert!((s.delta_r_slope - 2.0 * cone.lambda).abs() < 1e-10, "dΔr/dy at {y}");
        assert!(s.in_range);
        // A one-point table: the flange branch repeats the rigid point with the "no point" gap.
        let [left, right] = table.eval_points(y);
        assert_eq!((left.tread.gap, left.flange.gap, right.flange.gap), (0.0, SECONDARY_MAX_GAP, SECONDARY_MAX_GAP));
        close(left.tread.r, rl, "left tread point r");
        close(right.flange.delta, dr, "right flange point δ");
    }
    // Axle height: the central mean radius.
    assert!((table.axle_height - cone.r0).abs() < 1e-12);
    // Hertz at a node, by hand: A + B = ½(cos δ_wheel / r + κ_rail) for a straight cone generator.
    let i = 30;
    let row = table.rows[i];
    let (rl, _, dl, _, phi) = cone.at(row.y);
    let sum = 0.5 * ((dl - phi).cos() / rl + CROWN);
    assert!((row.hertz_left.curvature_sum - sum).abs() < 1e-12 * sum, "{} vs {sum}", row.hertz_left.curvature_sum);
    // Rolling curvature 2.2 1/m < crown 3.3 1/m: the patch is longer than wide.
    assert!(row.hertz_left.m_x > row.hertz_left.m_y);
    // Outside the range the end rows are used and flagged.
    let s = table.eval(0.0105);
    assert!(!s.in_range && (s.row.r_left - table.rows[n - 1].r_left).abs() < 1e-15);
}

#[test]
fn partner_points_are_read_by_name_and_interpolated() {
    // The coned wheel with a flange point on the left that closes its gap
    // linearly towards +y: gap = 2.5 mm − 0.2·y for the flange, 0 on the tread.
    let cone = Cone { r0: 0.45, lambda: 0.05, l: 0.75 };
    let mut text =
        String::from("# railfmu contact table, format 1\n# tape_circle_offset = 0.75\ny,r_left,r_right,delta_left,delta_right,roll,");
    text.push_str("curvature_wheel_left,curvature_rail_left,curvature_wheel_right,curvature_rail_right");
    let points = ["tread_left", "flange_left", "tread_right", "flange_right"];
    for p in points {
        text.push_str(&format!(",gap_{p},r_{p},delta_{p},curvature_wheel_{p},curvature_rail_{p}"));
    }
    text.push('\n');
    for i in 0..21 {
        let y = (i as f64 - 10.0) * 1e-3;
        let (rl, rr, dl, dr, phi) = cone.at(y);
        text.push_str(&format!("{y},{rl},{rr},{dl},{dr},{phi},0,{CROWN},0,{CROWN}"));
        let flange_gap = 0.0025 - 0.2 * y;
        let pts = [(0.0, rl, dl), (flange_gap, 0.48, 1.2), (0.0, rr, dr), (SECONDARY_MAX_GAP, rr, dr)];
        for (gap, r, d) in pts {
            text.push_str(&format!(",{gap},{r},{d},-20,{CROWN}"));
        }
        text.push('\n');
    }
    let table = from_text(&text).unwrap();
    assert_eq!(table.points.len(), 21);
    let y = 0.00437;
    let [left, right] = table.eval_points(y);
    assert!((left.flange.gap - (0.0025 - 0.2 * y)).abs() < 1e-15, "{}", left.flange.gap);
    assert!((left.flange.r - 0.48).abs() < 1e-15 && (left.flange.delta - 1.2).abs() < 1e-15);
    // Derived: δ_wheel of a left point = δ − φ, its axle position l + wheel_y (0).
    let phi = cone.roll_slope() * y;
    assert!((left.flange.delta_wheel - (1.2 - phi)).abs() < 1e-12);
    assert!((left.flange.axle_y - 0.75).abs() < 1e-15 && left.flange.wheel_y == 0.0);
    assert_eq!(right.flange.gap, SECONDARY_MAX_GAP);
    // The flange point's Hertz shape from its own curvatures (concave
    // flange root −20 1/m + crown 3.3 1/m is conformal: floored at 1 % of k_x).
    let at_node = table.eval_points(0.004)[0].flange;
    let kx_node = (1.2 - cone.roll_slope() * 0.004).cos() / 0.48;
    assert!((at_node.hertz.curvature_sum - 0.5 * (kx_node + 0.01 * kx_node)).abs() < 1e-12, "{}", at_node.hertz.curvature_sum);
}

// ---------------------------------------------------------------------------
// Refusals

/// A valid partner file (the cone) to break one thing at a time.
fn valid() -> String {
    Cone { r0: 0.45, lambda: 0.05, l: 0.75 }.file(11, 1e-3, "")
}

/// The 1-based line number of the first line containing `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn the_valid_partner_file_is_accepted() {
    assert_eq!(from_text(&valid()).unwrap().rows.len(), 11);
}

#[test]
fn missing_required_column_is_named_with_the_required_set() {
    // Drop the first column (roll) from the header and every row.
    let text: String =
        valid().lines().map(|l| if l.starts_with('#') { l } else { l.split_once(", ").unwrap().1 }).map(|l| format!("{l}\n")).collect();
    let m = refusal(&text);
    let header = line_of(&text, "curvature_rail_right, y");
    assert_names(
        &m,
        &[&format!("line {header}"), "`roll`", "required:", "y, r_left, r_right, delta_left, delta_right, roll, curvature_wheel_left"],
    );
}

#[test]
fn unknown_and_duplicate_columns_are_named() {
    let text = valid().replace("delta_left", "delta_lft");
    let header = line_of(&text, "delta_lft");
    let m = refusal(&text);
    assert_names(&m, &[&format!("line {header}, column 7"), "`delta_lft`", "known:", "gap_flange_right"]);
    let text = valid().replace("r_right,", "r_left,");
    assert_names(&refusal(&text), &[&format!("line {header}, column 8"), "`r_left` appears twice"]);
}

/// `valid()` with the value of `column` in data row `row` (0-based) replaced.
fn with_value(column: &str, row: usize, value: &str) -> (String, usize) {
    let text = valid();
    let header_line = line_of(&text, "roll, curvature");
    let names: Vec<&str> = text.lines().nth(header_line - 1).unwrap().split(',').map(str::trim).collect();
    let col = names.iter().position(|n| *n == column).unwrap();
    let target = header_line + 1 + row;
    let out: String = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == target {
                let mut f: Vec<String> = l.split(',').map(|s| s.trim().to_string()).collect();
                f[col] = value.to_string();
                f.join(",")
            } else {
                l.to_string()
            }
        })
        .map(|l| l + "\n")
        .collect();
    (out, target)
}

#[test]
fn values_that_do_not_parse_or_are_not_finite_are_named() {
    for (column, bad) in [("r_left", "0.45.1"), ("delta_right", "abc"), ("roll", "inf"), ("y", "NaN"), ("curvature_rail_left", "")] {
        let (text, line) = with_value(column, 4, bad);
        assert_names(&refusal(&text), &[&format!("line {line}, column `{column}`"), "not a finite number"]);
    }
}

#[test]
fn values_out_of_physical_range_are_named_with_the_allowed_range() {
    for (column, bad, allowed) in [
        ("r_left", "3.0", "0.05 m < r < 2 m"),
        ("r_right", "-0.45", "0.05 m < r < 2 m"),
        ("delta_left", "1.6", "|δ| < π/2 rad"),
        ("roll", "0.3", "|φ| < 0.2 rad"),
        ("curvature_wheel_left", "2e5", "|κ| ≤ 1e5 1/m"),
    ] {
        let (text, line) = with_value(column, 2, bad);
        assert_names(&refusal(&text), &[&format!("line {line}, column `{column}`"), "out of range", allowed]);
    }
    // A gap beyond the "no point" value, in a file with point columns.
    let mut table = coach_table();
    table.points[7][1].flange.gap = 0.006;
    let err = table_file::write(Vec::new(), &table, None).unwrap_err().to_string();
    assert_names(&err, &["row 7", "`gap_flange_right`", "0.006", "0 ≤ gap ≤ 0.005 m"]);
    table.points[7][1].flange.gap = SECONDARY_MAX_GAP;
    let text = to_text(&table, None);
    let line = line_of(&text, "gap_tread_left") + 8;
    let header: Vec<&str> = text.lines().nth(line_of(&text, "gap_tread_left") - 1).unwrap().split(',').collect();
    let col = header.iter().position(|c| *c == "gap_flange_right").unwrap();
    let broken: String = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            let mut l = l.to_string();
            if i + 1 == line {
                let mut f: Vec<&str> = l.split(',').collect();
                f[col] = "0.006";
                l = f.join(",");
            }
            l + "\n"
        })
        .collect();
    assert_names(&refusal(&broken), &[&format!("line {line}, column `gap_flange_right`"), "0 ≤ gap ≤ 0.005 m"]);
}

#[test]
fn y_must_increase_strictly_on_a_uniform_grid() {
    let (text, line) = with_value("y", 5, "-0.001");
    assert_names(
        &refusal(&text),
        &[&format!("line {line}, column `y`"), "does not exceed the previous row's -0.001", "strictly increasing"],
    );
    // A grid refined in the middle: refused with the node it misses.
    let (text, line) = with_value("y", 5, "0.0002");
    assert_names(
        &refusal(&text),
        &[&format!("line {line}, column `y`"), "off the uniform grid node", "GRID_TOLERANCE = 0.001", "resample"],
    );
    // Within the tolerance (a printed grid rounded to 1e-7 of a step) is uniform.
    let (text, _) = with_value("y", 5, "0.0000000001");
    assert!(from_text(&text).is_ok());
    // A stated step that the rows do not follow.
    let text = valid().replace("# tape_circle_offset", "# y_step = 0.0011\n# tape_circle_offset");
    let first_off = line_of(&text, "roll, curvature") + 2;
    assert_names(&refusal(&text), &[&format!("line {first_off}, column `y`"), "off the uniform grid"]);
}

#[test]
fn too_few_and_too_many_rows_are_refused_with_the_limit() {
    let text: String = valid().lines().take(5).map(|l| format!("{l}\n")).collect();
    assert_names(&refusal(&text), &["line 5", "after 1 data rows", "MIN_ROWS = 2"]);
    let header_only: String = valid().lines().take(4).map(|l| format!("{l}\n")).collect();
    assert_names(&refusal(&header_only), &["line 4", "after 0 data rows", "MIN_ROWS = 2"]);
    let n = table_file::MAX_ROWS + 1;
    let text = Cone { r0: 0.45, lambda: 0.05, l: 0.75 }.file(n, 0.09 / n as f64, "");
    let last = text.lines().count();
    assert_names(&refusal(&text), &[&format!("line {last}"), "MAX_ROWS = 40001", "40002 rows"]);
    // Stated and actual row counts must agree.
    let text = valid().replace("# tape_circle_offset", "# rows = 12\n# tape_circle_offset");
    assert_names(&refusal(&text), &["metadata `rows`", "states 12 rows, the file has 11"]);
}

#[test]
fn size_limits_name_the_limit_and_the_value() {
    // A header of more columns than allowed.
    let mut text = valid();
    let cols: Vec<String> = (0..70).map(|i| format!("c{i}")).collect();
    text = text.replace("roll, curvature_rail_right,", &format!("{},roll, curvature_rail_right,", cols.join(",")));
    let header = line_of(&text, "c0,c1");
    assert_names(&refusal(&text), &[&format!("line {header}"), "80 columns", "MAX_COLUMNS = 64"]);
    // A line longer than allowed.
    let long = format!("# {}\n", "x".repeat(table_file::MAX_LINE_BYTES + 10));
    let text = valid().replacen("# from", &format!("{long}# from"), 1);
    assert_names(&refusal(&text), &["line 2", "MAX_LINE_BYTES = 65536", "bytes or more"]);
    // Too many comment lines.
    let text = valid().replacen("# from", &"# a\n".repeat(table_file::MAX_COMMENT_LINES), 1);
    assert_names(
        &refusal(&text),
        &[&format!("line {}", table_file::MAX_COMMENT_LINES + 1), "MAX_COMMENT_LINES = 10000", "10001 comment lines"],
    );
    // A stream larger than allowed (blank lines of spaces, ignored but counted).
    let spaces = format!("{}\n", " ".repeat(60_000));
    let endless = valid().as_bytes().to_vec().into_iter().take(34).chain(spaces.into_bytes().into_iter().cycle());
    let reader = IterRead(Box::new(endless));
    let m = table_file::read(reader.take(table_file::MAX_FILE_BYTES + 1_000_000)).unwrap_err().to_string();
    assert_names(&m, &[&format!("MAX_FILE_BYTES = {}", table_file::MAX_FILE_BYTES), "bytes or more"]);
    // A file larger than allowed is refused by its size before reading.
    let path = scratch("large").join("big.csv");
    let f = std::fs::File::create(&path).unwrap();
    f.set_len(table_file::MAX_FILE_BYTES + 1).unwrap();
    let m = table_file::read_path(&path).unwrap_err().to_string();
    assert_names(
        &m,
        &[
            path.to_str().unwrap(),
            &format!("{} bytes", table_file::MAX_FILE_BYTES + 1),
            &format!("MAX_FILE_BYTES = {}", table_file::MAX_FILE_BYTES),
        ],
    );
}

/// A reader over a byte iterator (an endless stream).
struct IterRead(Box<dyn Iterator<Item = u8>>);

impl Read for IterRead {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let mut n = 0;
        for slot in buf.iter_mut() {
            match self.0.next() {
                Some(b) => *slot = b,
                None => break,
            }
            n += 1;
        }
        Ok(n)
    }
}

#[test]
fn marker_metadata_and_layout_errors_are_named() {
    let v = valid();
    assert_names(&refusal(&v.replacen("# railfmu contact table, format 1", "y,r", 1)), &["line 1", "format marker", "`y,r`"]);
    assert_names(&refusal(&v.replacen("format 1", "format 2", 1)), &["line 1", "format version `2`", "reads format 1"]);
    let t = v.replacen("# from", "# y_stpe = 0.001\n# from", 1);
    assert_names(&refusal(&t), &["line 2", "unknown metadata key `y_stpe`", "known:", "y_step", "fingerprint"]);
    let t = v.replacen("# tape_circle_offset = 0.75", "# tape_circle_offset = 5", 1);
    assert_names(&refusal(&t), &["line 3, metadata `tape_circle_offset`", "0.1 m < offset < 2 m"]);
    let t = v.replacen("# from", "# axle_height = 0.45\n# axle_height = 0.46\n# from", 1);
    assert_names(&refusal(&t), &["line 3, metadata `axle_height`", "given twice (also on line 2)"]);
    // Free comments with `=` in prose are not keys.
    assert!(from_text(&v.replacen("# from", "# Note: the cone is 1:20 = 0.05.\n# from", 1)).is_ok());
    // A provenance comes whole.
    let t = v.replacen("# from", "# wheel_file = cone.prw\n# from", 1);
    assert_names(&refusal(&t), &["line 2, metadata `wheel_sha256`", "missing", "rail_file"]);
    // A comment after the header, and a row of the wrong length.
    let header = line_of(&v, "roll, curvature");
    let t = v.replacen("roll, curvature_rail_right, y, delta_right, r_left, curvature_wheel_left, delta_left, r_right, curvature_rail_left, curvature_wheel_right\n", "roll, curvature_rail_right, y, delta_right, r_left, curvature_wheel_left, delta_left, r_right, curvature_rail_left, curvature_wheel_right\n# late\n", 1);
    assert_names(&refusal(&t), &[&format!("line {}", header + 1), "after the header"]);
    let (t, line) = with_value("roll", 3, "0,0");
    assert_names(&refusal(&t), &[&format!("line {line}"), "11 values", "10 columns"]);
    // The axle positions need the tape-circle offset when not given.
    let t = v.replacen("# tape_circle_offset = 0.75\n", "", 1);
    assert_names(&refusal(&t), &["column `axle_y_left` missing", "tape_circle_offset"]);
    // A jump line that does not parse, or lies off the table.
    let t = v.replacen("# from", "# jump = up 0 0 0 0 0 0 0\n# from", 1);
    assert_names(&refusal(&t), &["line 2, metadata `jump`", "side `up`", "`left` or `right`"]);
    let t = v.replacen("# from", "# jump = left 0.02 0 0 0 0 0 0\n# from", 1);
    assert_names(&refusal(&t), &["line 2, metadata `jump`", "outside the table"]);
    // No header at all.
    assert_names(&refusal("# railfmu contact table, format 1\n# y_step = 0.001\n"), &["line 2", "without a header row"]);
}

#[test]
fn point_columns_come_together_with_one_rigid_point_per_wheel() {
    let table = coach_table();
    let text = to_text(&table, None);
    // Without one required point column.
    let header = line_of(&text, "gap_tread_left");
    let names: Vec<&str> = text.lines().nth(header - 1).unwrap().split(',').collect();
    let col = names.iter().position(|c| *c == "r_flange_right").unwrap();
    let drop_col: String = text
        .lines()
        .map(|l| {
            if l.starts_with('#') {
                l.to_string()
            } else {
                let mut f: Vec<&str> = l.split(',').collect();
                f.remove(col);
                f.join(",")
            }
        })
        .map(|l| l + "\n")
        .collect();
    assert_names(&refusal(&drop_col), &[&format!("line {header}"), "`r_flange_right`", "required:", "gap_tread_left"]);
    // A row where neither left point is the rigid contact.
    let g_tread = names.iter().position(|c| *c == "gap_tread_left").unwrap();
    let g_flange = names.iter().position(|c| *c == "gap_flange_left").unwrap();
    let line = header + 3;
    let broken: String = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == line {
                let mut f: Vec<&str> = l.split(',').collect();
                f[g_tread] = "0.001";
                f[g_flange] = "0.002";
                f.join(",")
            } else {
                l.to_string()
            }
        })
        .map(|l| l + "\n")
        .collect();
    assert_names(
        &refusal(&broken),
        &[&format!("line {line}, columns `gap_tread_left` and `gap_flange_left`"), "rigid contact", "RIGID_GAP_TOLERANCE"],
    );
}

#[test]
fn the_writer_refuses_what_the_reader_would() {
    let mut table = coach_table();
    table.rows[3].r_left = f64::NAN;
    let m = table_file::write(Vec::new(), &table, None).unwrap_err().to_string();
    assert_names(&m, &["row 3", "`r_left`", "NaN"]);
    let table = coach_table();
    let mut prov = Provenance::new(Path::new("w.prw"), b"w", Path::new("r.prr"), b"r", &benchmark_setup(), &TableOptions::default());
    prov.wheel_file = "a\nb".into();
    let m = table_file::write(Vec::new(), &table, Some(&prov)).unwrap_err().to_string();
    assert_names(&m, &["`wheel_file`", "control characters"]);
    // Provenance::new keeps the file name only.
    let prov = Provenance::new(Path::new("/abs/dir/w.prw"), b"w", Path::new("r.prr"), b"r", &benchmark_setup(), &TableOptions::default());
    assert_eq!(prov.wheel_file, "w.prw");
}

// ---------------------------------------------------------------------------
// Fingerprint

#[test]
fn source_fingerprint_is_the_documented_sha256_and_changes_with_every_input() {
    use sha2::{Digest, Sha256};
    let (wheel, rail) = (b"wheel bytes".as_slice(), b"rail".as_slice());
    let setup = benchmark_setup();
    let options = TableOptions { ymax: 0.012, step: 5e-5 };
    // The documented canonical text, hashed here with sha2 directly.
    let mut text = format!("railfmu contact table source fingerprint 1\nwheel {} bytes\n", wheel.len()).into_bytes();
    text.extend_from_slice(wheel);
    text.extend_from_slice(format!("\nrail {} bytes\n", rail.len()).as_bytes());
    text.extend_from_slice(rail);
    text.extend_from_slice(
        b"\ngauge = 1.435\ngauge_depth = 0.014\nrail_rotation = 0\ntape_circle_offset = 0.75\nnominal_radius = 0.46\nsmoothing = 0\n",
    );
    text.extend_from_slice(format!("max_slope_angle = {}\ntable_ymax = 0.012\ntable_step = 0.00005\n", 85f64.to_radians()).as_bytes());
    let expected: String = Sha256::digest(&text).iter().map(|b| format!("{b:02x}")).collect();
    let key = table_file::source_fingerprint(wheel, rail, &setup, &options);
    assert_eq!(key, expected);
    // The same wheel spacing written as tape circles gives the same key.
    let tape = ContactSetup { wheel_spacing: WheelSpacing::TapeCircles { distance: 1.5 }, ..setup };
    assert_eq!(table_file::source_fingerprint(wheel, rail, &tape, &options), key);
    // Every input changes it (moving a byte between the files too).
    let changed = [
        table_file::source_fingerprint(b"wheel byte", b"srail", &setup, &options),
        table_file::source_fingerprint(wheel, b"rail ", &setup, &options),
        table_file::source_fingerprint(wheel, rail, &ContactSetup { gauge: 1.4351, ..setup }, &options),
        table_file::source_fingerprint(wheel, rail, &ContactSetup { gauge_depth: 0.015, ..setup }, &options),
        table_file::source_fingerprint(wheel, rail, &ContactSetup { rail_rotation: 0.025, ..setup }, &options),
        table_file::source_fingerprint(wheel, rail, &tape_at(1.51, setup), &options),
        table_file::source_fingerprint(wheel, rail, &ContactSetup { nominal_radius: 0.45, ..setup }, &options),
        table_file::source_fingerprint(wheel, rail, &smoothed(1e-9, setup), &options),
        table_file::source_fingerprint(wheel, rail, &setup, &TableOptions { ymax: 0.011, ..options }),
        table_file::source_fingerprint(wheel, rail, &setup, &TableOptions { step: 1e-4, ..options }),
    ];
    for (i, k) in changed.iter().enumerate() {
        assert_ne!(*k, key, "input {i} does not change the key");
    }
}

fn tape_at(distance: f64, s: ContactSetup) -> ContactSetup {
    ContactSetup { wheel_spacing: WheelSpacing::TapeCircles { distance }, ..s }
}

fn smoothed(smoothing: f64, s: ContactSetup) -> ContactSetup {
    ContactSetup { curve: railfmu::contact::profile::CurveOptions { smoothing, ..s.curve }, ..s }
}

#[test]
fn source_fingerprint_is_read_without_the_rows_and_checks_the_profiles() {
    let wheel = std::fs::read(data_common::profile("MBench_S1002_v3.prw")).unwrap();
    let rail = std::fs::read(data_common::profile("MBench_UIC60_v3.prr")).unwrap();
    let options = TableOptions { ymax: 0.003, step: 5e-4 };
    let g = WheelsetGeometry::symmetric(&profile("MBench_S1002_v3.prw"), &profile("MBench_UIC60_v3.prr"), &benchmark_setup()).unwrap();
    let table = ContactTable::build(&g, &options).unwrap();
    let prov =
        Provenance::new(Path::new("MBench_S1002_v3.prw"), &wheel, Path::new("MBench_UIC60_v3.prr"), &rail, &benchmark_setup(), &options);
    let mut text = to_text(&table, Some(&prov));
    // Rows that would not read: the metadata still does, the table does not.
    text.push_str("garbage,\n");
    let meta = table_file::read_metadata(text.as_bytes()).unwrap();
    assert_eq!(meta.source_fingerprint(), Some(table_file::source_fingerprint(&wheel, &rail, &benchmark_setup(), &options).as_str()));
    assert_eq!(meta.fingerprint.as_deref(), Some(table_file::fingerprint(&table).as_str()));
    assert!(table_file::read(text.as_bytes()).is_err());
    // The hashes agree with an independent SHA-256 (coreutils), when present.
    if let Ok(out) = Command::new("sha256sum").arg(data_common::profile("MBench_S1002_v3.prw")).output() {
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert_eq!(stdout.split_whitespace().next(), Some(meta.provenance.as_ref().unwrap().wheel_sha256.as_str()));
    }
    let p = meta.provenance.unwrap();
    p.check(&wheel, &rail).unwrap();
    let mut other = wheel.clone();
    other[100] ^= 1;
    assert_names(&p.check(&other, &rail).unwrap_err().to_string(), &["`wheel_sha256` does not match", &p.wheel_sha256]);
    assert_names(&p.check(&wheel, &wheel).unwrap_err().to_string(), &["`rail_sha256` does not match"]);
    // Settings edited in the file no longer give its fingerprint.
    let edited = to_text(&table, Some(&prov)).replace("# gauge = 1.435", "# gauge = 1.436");
    let p = table_file::read_metadata(edited.as_bytes()).unwrap().provenance.unwrap();
    assert_names(&p.check(&wheel, &rail).unwrap_err().to_string(), &["`source_fingerprint` does not match"]);
}

// ---------------------------------------------------------------------------
// Content fingerprint

/// A named column read from a value.
type Column<T> = (&'static str, fn(&T) -> f64);

/// The row columns in the order docs/CONTACT.md and the module docs give.
const ROW_COLUMNS: [Column<TableRow>; 19] = [
    ("y", |r| r.y),
    ("r_left", |r| r.r_left),
    ("r_right", |r| r.r_right),
    ("delta_left", |r| r.delta_left),
    ("delta_right", |r| r.delta_right),
    ("roll", |r| r.roll),
    ("wheel_y_left", |r| r.wheel_y_left),
    ("rail_y_left", |r| r.rail_y_left),
    ("wheel_y_right", |r| r.wheel_y_right),
    ("rail_y_right", |r| r.rail_y_right),
    ("axle_y_left", |r| r.axle_y_left),
    ("axle_y_right", |r| r.axle_y_right),
    ("z", |r| r.z),
    ("curvature_wheel_left", |r| r.curvature_wheel_left),
    ("curvature_rail_left", |r| r.curvature_rail_left),
    ("curvature_wheel_right", |r| r.curvature_wheel_right),
    ("curvature_rail_right", |r| r.curvature_rail_right),
    ("delta_wheel_left", |r| r.delta_wheel_left),
    ("delta_wheel_right", |r| r.delta_wheel_right),
];

/// The quantities of a candidate point in the documented order.
const POINT_QUANTITIES: [Column<ContactPoint>; 8] = [
    ("gap", |p| p.gap),
    ("r", |p| p.r),
    ("delta", |p| p.delta),
    ("axle_y", |p| p.axle_y),
    ("wheel_y", |p| p.wheel_y),
    ("delta_wheel", |p| p.delta_wheel),
    ("curvature_wheel", |p| p.curvature_wheel),
    ("curvature_rail", |p| p.curvature_rail),
];

#[test]
fn content_fingerprint_is_the_documented_sha256_of_the_numbers() {
    use sha2::{Digest, Sha256};
    let mut names: Vec<String> = ROW_COLUMNS.iter().map(|(n, _)| n.to_string()).collect();
    for wheel in ["left", "right"] {
        for point in ["tread", "flange"] {
            names.extend(POINT_QUANTITIES.iter().map(|(q, _)| format!("{q}_{point}_{wheel}")));
        }
    }
    assert_eq!(table_file::column_names(), names.iter().map(String::as_str).collect::<Vec<_>>());
    // The documented layout, hashed here with sha2 directly.
    let by_hand = |t: &ContactTable| {
        let mut bytes = b"railfmu contact table contents 1\n".to_vec();
        let mut word = |w: u64| bytes.extend_from_slice(&w.to_le_bytes());
        word(t.rows.len() as u64);
        word(if t.points.is_empty() { 19 } else { 51 });
        word(t.jumps.len() as u64);
        [t.y0, t.step, t.axle_height].iter().for_each(|v| word(v.to_bits()));
        for (i, row) in t.rows.iter().enumerate() {
            ROW_COLUMNS.iter().for_each(|(_, f)| word(f(row).to_bits()));
            if let Some(pairs) = t.points.get(i) {
                for pair in pairs {
                    for p in [&pair.tread, &pair.flange] {
                        POINT_QUANTITIES.iter().for_each(|(_, f)| word(f(p).to_bits()));
                    }
                }
            }
        }
        for j in &t.jumps {
            word(if j.side == Side::Left { 0 } else { 1 });
            for v in [j.y, j.wheel_y_below, j.wheel_y_above, j.rail_y_below, j.rail_y_above, j.delta_below, j.delta_above] {
                word(v.to_bits());
            }
        }
        Sha256::digest(&bytes).iter().map(|b| format!("{b:02x}")).collect::<String>()
    };
    let mut table = coach_table();
    assert!(!table.jumps.is_empty() && !table.points.is_empty());
    assert_eq!(table_file::fingerprint(&table), by_hand(&table));
    // A jump's side and numbers are part of it.
    let key = table_file::fingerprint(&table);
    table.jumps[0].side = if table.jumps[0].side == Side::Left { Side::Right } else { Side::Left };
    assert_ne!(table_file::fingerprint(&table), key);
    table = coach_table();
    table.jumps[1].delta_above = f64::from_bits(table.jumps[1].delta_above.to_bits() + 1);
    assert_ne!(table_file::fingerprint(&table), key);
    // The Hertz shapes are not (they follow from the other numbers).
    table = coach_table();
    table.rows[10].hertz_left.m_x += 1.0;
    table.points[10][0].tread.hertz.m_y += 1.0;
    assert_eq!(table_file::fingerprint(&table), key);
    // A one-point table hashes its 19 columns.
    table.points.clear();
    assert_eq!(table_file::fingerprint(&table), by_hand(&table));
    assert_ne!(table_file::fingerprint(&table), key);
}

/// `text` with the value in `column` of the data row on line `line` (1-based) replaced by `f(value)`.
fn edit_value(text: &str, line: usize, column: &str, f: impl Fn(f64) -> f64) -> String {
    let header = line_of(text, "y,r_left,");
    let col = text.lines().nth(header - 1).unwrap().split(',').position(|c| c == column).unwrap();
    text.lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == line {
                let mut fields: Vec<String> = l.split(',').map(str::to_string).collect();
                fields[col] = f(fields[col].parse().unwrap()).to_string();
                fields.join(",") + "\n"
            } else {
                format!("{l}\n")
            }
        })
        .collect()
}

/// The next float towards zero (one unit in the last place; the smallest
/// positive one for ±0), which stays within every column's range.
fn ulp_step(v: f64) -> f64 {
    if v == 0.0 { f64::from_bits(1) } else { f64::from_bits(v.to_bits() - 1) }
}

#[test]
fn a_stated_fingerprint_refuses_any_number_changed_by_one_ulp() {
    let table = coach_table();
    let key = table_file::fingerprint(&table);
    let text = to_text(&table, None);
    let fp_line = line_of(&text, "# fingerprint = ");
    assert_eq!(text.lines().nth(fp_line - 1).unwrap(), format!("# fingerprint = {key}"));
    let row = line_of(&text, "y,r_left,") + 200;
    for column in table_file::column_names() {
        let edited = edit_value(&text, row, column, ulp_step);
        assert_ne!(edited, text, "{column}");
        assert_names(&refusal(&edited), &[&format!("line {fp_line}, metadata `fingerprint`"), &key, "changed after writing"]);
        // Without the stated fingerprint the edited table reads, with another key.
        let unkeyed: String = edited.lines().filter(|l| !l.starts_with("# fingerprint")).map(|l| format!("{l}\n")).collect();
        let back = from_text(&unkeyed).unwrap_or_else(|e| panic!("{column}: {e}"));
        assert_ne!(table_file::fingerprint(&back), key, "{column}: one ulp does not change the fingerprint");
    }
    // The grid and axle height too.
    for key_name in ["y_first", "y_step", "axle_height"] {
        let prefix = format!("# {key_name} = ");
        let edited: String = text
            .lines()
            .map(|l| match l.strip_prefix(&prefix) {
                Some(v) => format!("{prefix}{}\n", ulp_step(v.parse().unwrap())),
                None => format!("{l}\n"),
            })
            .collect();
        assert_ne!(edited, text);
        assert_names(&refusal(&edited), &[&format!("line {fp_line}, metadata `fingerprint`")]);
    }
    // A malformed stated fingerprint is named as such.
    let bad = text.replace(&format!("# fingerprint = {key}"), "# fingerprint = 12ab");
    assert_names(&refusal(&bad), &[&format!("line {fp_line}, metadata `fingerprint`"), "`12ab`", "64 lower-case hexadecimal digits"]);
}

// ---------------------------------------------------------------------------
// railfmu geometry --table-out

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railfmu-table-file-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The grid of the CLI tests.
const GRID: [&str; 4] = ["--ymax", "0.008", "--step", "0.0002"];

/// Runs `railfmu geometry … --json --table-out OUT` and returns its JSON text.
fn geometry(extra: &[&str], out: &Path) -> String {
    let wheel = data_common::profile("MBench_S1002_v3.prw");
    let rail = data_common::profile("MBench_UIC60_v3.prr");
    let mut args = vec!["geometry", "--wheel", wheel.to_str().unwrap(), "--rail", rail.to_str().unwrap()];
    args.extend_from_slice(&["--json", "--table-out", out.to_str().unwrap()]);
    args.extend_from_slice(extra);
    let o = Command::new(env!("CARGO_BIN_EXE_railfmu")).args(&args).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

/// The text of a top-level key's value in a JSON document, whitespace
/// removed. (Compared as text: serde_json's default float parser is not
/// exact to the last bit, its printer is.)
fn raw(json: &str, key: &str) -> String {
    let start = json.find(&format!("\n  \"{key}\": ")).unwrap_or_else(|| panic!("no key {key}")) + key.len() + 7;
    let mut depth = 0i32;
    let mut end = start;
    for (i, c) in json[start..].char_indices() {
        match c {
            '[' | '{' => depth += 1,
            ']' | '}' => depth -= 1,
            ',' | '\n' if depth == 0 => {
                end = start + i;
                break;
            }
            _ => {}
        }
        end = start + i + c.len_utf8();
    }
    json[start..end].chars().filter(|c| !c.is_whitespace()).collect()
}

/// The JSON text of a value as `railfmu geometry --json` prints it (keys sorted).
fn as_json<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_string(&serde_json::to_value(v).unwrap()).unwrap()
}

#[test]
fn geometry_table_out_reads_back_with_the_json_rows_and_honours_every_option() {
    let dir = scratch("cli");
    let base = dir.join("base.csv");
    let json = geometry(&GRID, &base);
    let (table, meta) = table_file::read_path(&base).unwrap();
    // The rows, jumps and axle height equal the JSON report of the same run, number for number.
    assert_eq!(as_json(&table.rows), raw(&json, "table"));
    assert_eq!(as_json(&table.jumps), raw(&json, "jumps"));
    assert_eq!(as_json(&table.axle_height), raw(&json, "axle_height"));
    assert_eq!(table.rows.len(), 81);
    let p = meta.provenance.as_ref().unwrap();
    assert_eq!((p.wheel_file.as_str(), p.rail_file.as_str()), ("MBench_S1002_v3.prw", "MBench_UIC60_v3.prr"));
    assert_eq!(p.options, TableOptions { ymax: 0.008, step: 0.0002 });
    // `auto` applied no rotation to the inclined benchmark rail; the defaults are in the file.
    assert_eq!((p.setup.rail_rotation, p.setup.gauge, p.setup.gauge_depth, p.setup.nominal_radius), (0.0, 1.435, 0.014, 0.46));
    assert!((p.setup.wheel_spacing.tape_circle_offset() - 0.75).abs() < 1e-15);
    let wheel = std::fs::read(data_common::profile("MBench_S1002_v3.prw")).unwrap();
    let rail = std::fs::read(data_common::profile("MBench_UIC60_v3.prr")).unwrap();
    p.check(&wheel, &rail).unwrap();
    let base_text = std::fs::read_to_string(&base).unwrap();
    // Each option changes the file: its metadata value, the fingerprint and the rows.
    // The tape-circle offset is half the back-to-back distance plus the flange back.
    let cases: [(&[&str], String); 7] = [
        (&["--radius", "0.5"], "# nominal_radius = 0.5\n".into()),
        (&["--gauge", "1.437"], "# gauge = 1.437\n".into()),
        (&["--gauge-depth", "0.012"], "# gauge_depth = 0.012\n".into()),
        (&["--back-to-back", "1.362"], format!("# tape_circle_offset = {}\n", 0.5 * 1.362 - (-0.070))),
        (&["--flange-back", "0.071"], format!("# tape_circle_offset = {}\n", 0.5 * 1.360 - (-0.071))),
        (&["--inclination", "0.01"], format!("# rail_rotation = {}\n", 0.01f64.atan())),
        (&["--smooth", "1e-9"], "# smoothing = 0.000000001\n".into()),
    ];
    for (args, line) in cases {
        let path = dir.join("changed.csv");
        let json = geometry(&[&GRID[..], args].concat(), &path);
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.contains(&line), "{args:?}: `{}` not in the metadata", line.trim());
        let (t, m) = table_file::read_path(&path).unwrap();
        assert_ne!(m.source_fingerprint(), meta.source_fingerprint(), "{args:?}");
        assert_ne!(m.fingerprint, meta.fingerprint, "{args:?}");
        assert_ne!(as_json(&t.rows), as_json(&table.rows), "{args:?}: rows unchanged");
        assert_eq!(as_json(&t.rows), raw(&json, "table"), "{args:?}");
        assert_ne!(text, base_text);
    }
    // The grid options set the file's grid.
    let path = dir.join("grid.csv");
    geometry(&["--ymax", "0.005", "--step", "0.0005"], &path);
    let (t, _) = table_file::read_path(&path).unwrap();
    assert_eq!((t.rows.len(), t.y0), (21, -0.005));
    assert!((t.step - 0.0005).abs() < 1e-18);
}

#[test]
fn geometry_table_out_into_a_missing_folder_names_the_option() {
    let wheel = data_common::profile("MBench_S1002_v3.prw");
    let rail = data_common::profile("MBench_UIC60_v3.prr");
    let out = Command::new(env!("CARGO_BIN_EXE_railfmu"))
        .args(["geometry", "--wheel", wheel.to_str().unwrap(), "--rail", rail.to_str().unwrap(), "--step", "0.001"])
        .args(["--table-out", "/nonexistent-dir/t.csv"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert_names(&String::from_utf8_lossy(&out.stderr), &["--table-out", "/nonexistent-dir/t.csv"]);
}

#[test]
fn geometry_table_out_is_the_nonlinear_models_table_bit_for_bit() {
    use railfmu::dynamics::nonlinear::NonlinearModel;
    use railfmu::vehicle::{self, Assembly, ContactSpec};
    let dir = data_common::profiles_dir();
    let asm = Assembly::new(&vehicle::load("wickens-wheelset").unwrap()).unwrap();
    let wheel = data_common::profile("MBench_S1002_v3.prw");
    // The benchmark rail (inclined in its file: `auto` rotates it by 0) at the
    // default track, and an upright UIC60 (`auto`: 1:40) at another gauge and
    // back-to-back distance.
    for (rail, gauge, back_to_back) in [("MBench_UIC60_v3.prr", 1.435, 1.360), ("uic60_true.prr", 1.437, 1.362)] {
        let spec = ContactSpec {
            wheel: Some("MBench_S1002_v3.prw".into()),
            rail: Some(rail.into()),
            gauge,
            back_to_back,
            ..ContactSpec::coned("polach")
        };
        let model = NonlinearModel::new(&asm, &spec, &dir).unwrap();
        let built = model.table().unwrap();
        let out = scratch("model").join(format!("{rail}.csv"));
        let o = Command::new(env!("CARGO_BIN_EXE_railfmu"))
            .args(["geometry", "--wheel", wheel.to_str().unwrap(), "--rail", data_common::profile(rail).to_str().unwrap()])
            .args(["--gauge", &gauge.to_string(), "--back-to-back", &back_to_back.to_string()])
            .args(["--r0", &asm.wheelsets[0].r0.to_string()])
            .args(["--ymax", "0.012", "--step", "0.00005", "--table-out", out.to_str().unwrap()])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{stderr}");
        let (read, meta) = table_file::read_path(&out).unwrap();
        assert_bit_identical(built, &read);
        let key = table_file::fingerprint(built);
        assert_eq!(meta.fingerprint.as_deref(), Some(key.as_str()), "{rail}");
        assert!(stderr.contains(&key) && !stderr.contains("note:"), "{rail}: {stderr}");
        assert_eq!(read.rows.len(), 481);
    }
}
