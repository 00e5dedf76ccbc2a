//! neckload's OpenSim storage files (`sweep --csv F.sto`, `simulate --csv
//! F.sto` and `F.mot`) against what OpenSim 4.6 read from them
//! (tests/reference/storage/opensim_read.json, written by
//! make_storage_reference.py beside it): written afresh, each has the
//! labels, times and values OpenSim read, and the motion drives OpenSim's
//! HYOID to the pose neckload's kinematics gives.

use neckload::core::chain::kinematics::ChainKinematics;
use serde_json::Value;

mod common;

use common::num;

fn reference() -> Value {
    common::reference_json("storage/opensim_read.json")
}

/// A storage file: whether inDegrees, the labels after `time`, the times
/// and the rows after the time.
struct Storage {
    in_degrees: bool,
    labels: Vec<String>,
    times: Vec<f64>,
    values: Vec<Vec<f64>>,
}

fn parse(text: &str) -> Storage {
    let lines: Vec<&str> = text.lines().collect();
    let end = lines
        .iter()
        .position(|l| l.trim() == "endheader")
        .expect("endheader");
    let in_degrees = lines[..end].iter().any(|l| l.trim() == "inDegrees=yes");
    let labels: Vec<String> = lines[end + 1].split('\t').map(String::from).collect();
    assert_eq!(labels[0], "time");
    let rows: Vec<Vec<f64>> = lines[end + 2..]
        .iter()
        .map(|l| {
            l.split('\t')
                .map(|c| c.parse::<f64>().expect("a number or NaN"))
                .collect()
        })
        .collect();
    let header_rows = lines[..end]
        .iter()
        .find_map(|l| l.strip_prefix("nRows="))
        .expect("nRows");
    assert_eq!(header_rows.parse::<usize>().ok(), Some(rows.len()));
    Storage {
        in_degrees,
        labels: labels[1..].to_vec(),
        times: rows.iter().map(|r| r[0]).collect(),
        values: rows.iter().map(|r| r[1..].to_vec()).collect(),
    }
}

fn same(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0)
}

/// The file `name` written by the CLI with the reference's command.
fn written(r: &Value, name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("neckload-storage-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let path = dir.join(name);
    let out = path.display().to_string();
    let (code, _, err) = common::neckload_with(&r["commands"][name], &["--csv", &out]);
    assert_eq!(code, 0, "{err}");
    std::fs::read_to_string(&path).expect("written")
}

#[test]
fn opensim_reads_what_neckload_writes() {
    let r = reference();
    for (name, want) in r["files"].as_object().expect("files") {
        let got = parse(&written(&r, name));
        let labels: Vec<&str> = want["labels"]
            .as_array()
            .expect("labels")
            .iter()
            .map(|l| l.as_str().expect("a label"))
            .collect();
        assert_eq!(got.labels, labels, "{name}'s labels");
        assert_eq!(got.in_degrees, want["in_degrees"] == true, "{name}");
        let times = want["times"].as_array().expect("times");
        assert_eq!(got.times.len(), times.len(), "{name}'s rows");
        for (i, t) in times.iter().enumerate() {
            assert!(same(got.times[i], num(t)), "{name} row {i}'s time");
            for (c, v) in want["values"][i]
                .as_array()
                .expect("a row")
                .iter()
                .enumerate()
            {
                // OpenSim writes NaN as null in its JSON.
                let v = v.as_f64().unwrap_or(f64::NAN);
                assert!(same(got.values[i][c], v), "{name} row {i} {}", labels[c]);
            }
        }
    }
}

#[test]
fn the_motion_drives_opensims_hyoid_to_neckloads_pose() {
    let r = reference();
    let m = common::hyoid();
    let d = &r["drive"];
    // The .mot's last row, in radians, as OpenSim held it after assembly.
    let q: Vec<f64> = m
        .coordinates
        .iter()
        .map(|c| num(&d["radians"][&c.name]))
        .collect();
    for c in &m.coordinates {
        let (set, held) = (num(&d["radians"][&c.name]), num(&d["held"][&c.name]));
        assert!((set - held).abs() < 1e-9, "{}: {set} vs {held}", c.name);
    }
    let kin = ChainKinematics::new(&m, &q).expect("a pose");
    let skull = m.head().expect("a skull");
    let (_, origin) = kin.opensim_placement(&m, skull);
    for a in 0..3 {
        let want = num(&d["skull_origin_in_ground_m"][a]);
        assert!(
            (origin[a] - want).abs() < 1e-9,
            "axis {a}: {} vs {want}",
            origin[a]
        );
    }
    // And it is the motion neckload writes now, in radians.
    let mot = parse(&written(&r, "rear8.mot"));
    assert!(!mot.in_degrees);
    let last = mot.values.last().expect("rows");
    for (k, c) in m.coordinates.iter().enumerate() {
        assert_eq!(mot.labels[k], c.name);
        assert!(same(last[k], q[k]), "{}", c.name);
    }
}
