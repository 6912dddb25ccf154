//! A MAT v4 trajectory reader written from the format description (test support, shared with
//! the examples' gearsim tests): reads every matrix and the Dymola / OpenModelica layout.
#![allow(dead_code)]

/// The payload of one MAT v4 matrix, by its type code's precision.
#[derive(Debug, Clone, PartialEq)]
enum Data {
    Text(Vec<u8>),
    Int(Vec<i32>),
    Double(Vec<f64>),
}

#[derive(Debug, Clone)]
struct Matrix {
    name: String,
    kind: i32,
    rows: usize,
    cols: usize,
    data: Data,
}

/// Reads every matrix of a MAT v4 file (little endian, real, full matrices only).
fn read_matrices(bytes: &[u8]) -> Vec<Matrix> {
    let mut at = 0;
    let mut out = vec![];
    while at < bytes.len() {
        let mut take = |n: usize| {
            let s = &bytes[at..at + n];
            at += n;
            s
        };
        let h: Vec<i32> = (0..5)
            .map(|_| i32::from_le_bytes(take(4).try_into().unwrap()))
            .collect();
        let (kind, rows, cols, imagf, namlen) = (h[0], h[1], h[2], h[3], h[4]);
        let (m, o, p, t) = (kind / 1000, kind / 100 % 10, kind / 10 % 10, kind % 10);
        assert_eq!((m, o, imagf), (0, 0, 0), "little endian, real");
        assert!(t == 0 || t == 1, "full numeric or text matrix");
        let name_bytes = take(namlen as usize);
        assert_eq!(name_bytes.last(), Some(&0), "name ends with NUL");
        let name = String::from_utf8(name_bytes[..name_bytes.len() - 1].to_vec()).unwrap();
        let (rows, cols) = (rows as usize, cols as usize);
        let n = rows * cols;
        let data = match p {
            0 => Data::Double(
                take(8 * n)
                    .chunks(8)
                    .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
                    .collect(),
            ),
            2 => Data::Int(
                take(4 * n)
                    .chunks(4)
                    .map(|c| i32::from_le_bytes(c.try_into().unwrap()))
                    .collect(),
            ),
            5 => Data::Text(take(n).to_vec()),
            _ => panic!("unexpected precision {p} in {name}"),
        };
        out.push(Matrix {
            name,
            kind,
            rows,
            cols,
            data,
        });
    }
    out
}

/// Column `j` of a text matrix (column-major), trailing NUL and spaces removed.
fn text_column(m: &Matrix, j: usize) -> String {
    let Data::Text(bytes) = &m.data else {
        panic!("{} is not text", m.name)
    };
    let s = &bytes[j * m.rows..(j + 1) * m.rows];
    String::from_utf8(s.to_vec())
        .unwrap()
        .trim_end_matches(['\0', ' '])
        .to_string()
}

/// Row `i` of a text matrix.
fn text_row(m: &Matrix, i: usize) -> String {
    let Data::Text(bytes) = &m.data else {
        panic!("{} is not text", m.name)
    };
    let s: Vec<u8> = (0..m.cols).map(|j| bytes[j * m.rows + i]).collect();
    String::from_utf8(s)
        .unwrap()
        .trim_end_matches(['\0', ' '])
        .to_string()
}

fn doubles(m: &Matrix) -> &[f64] {
    match &m.data {
        Data::Double(v) => v,
        _ => panic!("{} is not double", m.name),
    }
}

/// One variable read back: name, description, unit (from `[...]`), value per time point.
#[derive(Debug)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub unit: String,
    pub values: Vec<f64>,
    pub constant: bool,
}

/// Reads a trajectory file as the Modelica tools do, checking the layout on the way.
pub fn read_trajectory(bytes: &[u8]) -> Vec<Variable> {
    let m = read_matrices(bytes);
    let names: Vec<&str> = m.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "Aclass",
            "name",
            "description",
            "dataInfo",
            "data_1",
            "data_2"
        ]
    );
    let kinds: Vec<i32> = m.iter().map(|m| m.kind).collect();
    assert_eq!(kinds, [51, 51, 51, 20, 0, 0], "MOPT types");
    let [aclass, name, description, info, data_1, data_2] = [0, 1, 2, 3, 4, 5].map(|i| &m[i]);
    assert_eq!((aclass.rows, aclass.cols), (4, 11));
    let rows: Vec<String> = (0..4).map(|i| text_row(aclass, i)).collect();
    assert_eq!(rows, ["Atrajectory", "1.1", "", "binTrans"]);

    // binTrans: one name / description per column, dataInfo 4 × n, data_1 n1 × 2,
    // data_2 n2 × (time points).
    let n = name.cols;
    assert_eq!(description.cols, n);
    assert_eq!((info.rows, info.cols), (4, n));
    assert_eq!(data_1.cols, 2);
    let Data::Int(info) = &info.data else {
        panic!("dataInfo is not int32")
    };
    let (d1, d2) = (doubles(data_1), doubles(data_2));
    let (n1, n2) = (data_1.rows, data_2.rows);
    let points = data_2.cols;
    // Row 1 of data_2 is time, row 1 of data_1 its start and end values.
    let time: Vec<f64> = (0..points).map(|k| d2[k * n2]).collect();
    if points > 0 {
        assert_eq!(d1[0].to_bits(), time[0].to_bits());
        assert_eq!(d1[n1].to_bits(), time[points - 1].to_bits());
    }
    (0..n)
        .map(|j| {
            let [matrix, index, interpolation, extrapolation] =
                [0, 1, 2, 3].map(|r| info[j * 4 + r]);
            assert_eq!(interpolation, 0, "linear interpolation");
            let row = index.unsigned_abs() as usize - 1;
            let sign = f64::from(index.signum());
            let (values, constant) = match matrix {
                // The abscissa: time, row 1 of data_2.
                0 => {
                    assert_eq!((index, extrapolation), (1, -1));
                    (time.clone(), false)
                }
                1 => {
                    assert_eq!(extrapolation, 0, "constants hold outside the time range");
                    assert!(row < n1);
                    assert_eq!(d1[row].to_bits(), d1[n1 + row].to_bits(), "start = end");
                    (vec![sign * d1[row]; points], true)
                }
                2 => {
                    assert_eq!(extrapolation, -1, "undefined outside the time range");
                    assert!(row < n2);
                    (
                        (0..points).map(|k| sign * d2[k * n2 + row]).collect(),
                        false,
                    )
                }
                other => panic!("dataInfo matrix {other}"),
            };
            let description = text_column(description, j);
            let unit = description
                .rfind('[')
                .filter(|_| description.ends_with(']'))
                .map(|i| description[i + 1..description.len() - 1].to_string())
                .unwrap_or_default();
            Variable {
                name: text_column(name, j),
                description,
                unit,
                values,
                constant,
            }
        })
        .collect()
}
