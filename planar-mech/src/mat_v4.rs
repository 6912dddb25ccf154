//! MAT v4 result files in the Dymola / OpenModelica trajectory layout (`Aclass`, `name`,
//! `description`, `dataInfo`, `data_1`, `data_2`, transposed "binTrans" storage), so that
//! Modelica users' tools (Dymola, OpenModelica/OMEdit, DyMat, …) read our results.
//! The layout is documented in docs/results.md.

use std::io::{self, Write};
use std::path::Path;

use crate::run::Run;

/// MOPT type code of a text matrix: IEEE little endian (M = 0), O = 0, uint8 (P = 5), text (T = 1).
const TEXT: i32 = 51;
/// MOPT type code of an int32 matrix (P = 2, numeric).
const INT32: i32 = 20;
/// MOPT type code of a double matrix (P = 0, numeric).
const DOUBLE: i32 = 0;

/// Description of the time column.
const TIME_DESCRIPTION: &str = "Time [s]";

fn invalid(message: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, message)
}

fn dimension(n: usize, what: &str) -> io::Result<i32> {
    i32::try_from(n).map_err(|_| invalid(format!("MAT v4: {what} = {n} exceeds the int32 range")))
}

/// Writes one MAT v4 matrix header: type, mrows, ncols, imagf, namlen, then the name + NUL.
fn header<W: Write>(w: &mut W, name: &str, kind: i32, rows: usize, cols: usize) -> io::Result<()> {
    let rows = dimension(rows, &format!("{name} rows"))?;
    let cols = dimension(cols, &format!("{name} columns"))?;
    let namlen = dimension(name.len() + 1, &format!("{name} name length"))?;
    for v in [kind, rows, cols, 0, namlen] {
        w.write_all(&v.to_le_bytes())?;
    }
    w.write_all(name.as_bytes())?;
    w.write_all(&[0])
}

/// A text matrix whose columns are the strings (the transposed layout of "binTrans": one
/// string per column, stored contiguously), padded with NUL to the longest (at least 1 row).
fn text_columns<W: Write>(w: &mut W, name: &str, strings: &[&str]) -> io::Result<()> {
    let rows = strings.iter().map(|s| s.len()).max().unwrap_or(0).max(1);
    header(w, name, TEXT, rows, strings.len())?;
    for s in strings {
        w.write_all(s.as_bytes())?;
        w.write_all(&vec![0; rows - s.len()])?;
    }
    Ok(())
}

/// The `Aclass` matrix: 4 rows × 11 columns, one string per row, space padded (as Dymola and
/// OpenModelica write it), stored column-major.
fn aclass<W: Write>(w: &mut W) -> io::Result<()> {
    const ROWS: [&[u8]; 4] = [b"Atrajectory", b"1.1", b"", b"binTrans"];
    const COLS: usize = 11;
    header(w, "Aclass", TEXT, ROWS.len(), COLS)?;
    for col in 0..COLS {
        for row in ROWS {
            w.write_all(&[row.get(col).copied().unwrap_or(b' ')])?;
        }
    }
    Ok(())
}

fn doubles<W: Write>(w: &mut W, values: impl IntoIterator<Item = f64>) -> io::Result<()> {
    for v in values {
        w.write_all(&v.to_le_bytes())?;
    }
    Ok(())
}

/// The `dataInfo` columns [matrix, signed row, 0 (linear interpolation), extrapolation]: time,
/// then each channel in `data_1` (constant) or `data_2`.
fn data_info(constant: &[bool]) -> io::Result<Vec<[i32; 4]>> {
    let mut info = vec![[0, 1, 0, -1]];
    let (mut next_constant, mut next_trajectory) = (2usize, 2usize);
    for &c in constant {
        let (matrix, next, extrapolation) = if c {
            (1, &mut next_constant, 0)
        } else {
            (2, &mut next_trajectory, -1)
        };
        info.push([matrix, dimension(*next, "dataInfo row")?, 0, extrapolation]);
        *next += 1;
    }
    Ok(info)
}

impl Run {
    /// Writes the run as a MAT v4 file in the Dymola / OpenModelica trajectory layout
    /// (docs/results.md): `time` and every channel by name, descriptions `[unit]`, channels
    /// that are constant over the run in `data_1`, the others in `data_2`. Values are written
    /// as doubles, exactly.
    ///
    /// Fails with `InvalidInput` when a channel's length differs from the time column's, or a
    /// dimension exceeds the int32 range of MAT v4.
    pub fn write_mat(&self, path: &Path) -> io::Result<()> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let mut w = io::BufWriter::new(std::fs::File::create(path)?);
        self.write_mat_to(&mut w)?;
        w.flush()
    }

    /// Writes the MAT v4 file of [`write_mat`](Run::write_mat) to any writer.
    pub fn write_mat_to<W: Write>(&self, w: W) -> io::Result<()> {
        self.write_mat_with_text(w, &[])
    }

    /// Writes the MAT v4 file of [`write_mat`](Run::write_mat) followed by one text matrix
    /// per `(name, text)` (a single column holding the text, e.g. a JSON provenance record;
    /// readers of the trajectory layout ignore matrices they do not know).
    pub fn write_mat_with_text<W: Write>(
        &self,
        mut w: W,
        texts: &[(&str, &str)],
    ) -> io::Result<()> {
        let rows = self.checked_rows()?;
        // Constant channels (bit-identical in every row) go to data_1, the others to data_2.
        let constant: Vec<bool> = self
            .columns
            .iter()
            .map(|c| match c.first() {
                Some(first) => c.iter().all(|v| v.to_bits() == first.to_bits()),
                None => false,
            })
            .collect();

        let mut names: Vec<&str> = vec!["time"];
        names.extend(self.channels.iter().map(|(n, _)| n.as_str()));
        let descriptions: Vec<String> = std::iter::once(TIME_DESCRIPTION.to_string())
            .chain(self.channels.iter().map(|(_, unit)| format!("[{unit}]")))
            .collect();
        let descriptions: Vec<&str> = descriptions.iter().map(String::as_str).collect();

        let info = data_info(&constant)?;
        aclass(&mut w)?;
        text_columns(&mut w, "name", &names)?;
        text_columns(&mut w, "description", &descriptions)?;
        header(&mut w, "dataInfo", INT32, 4, info.len())?;
        for column in &info {
            for v in column {
                w.write_all(&v.to_le_bytes())?;
            }
        }

        self.write_data(&mut w, &constant, rows)?;
        for (name, text) in texts {
            text_columns(&mut w, name, &[text])?;
        }
        Ok(())
    }

    /// The number of rows, checking that every channel has a column of that length.
    fn checked_rows(&self) -> io::Result<usize> {
        let rows = self.time.len();
        if self.columns.len() != self.channels.len() {
            return Err(invalid(format!(
                "MAT v4: {} channels but {} columns",
                self.channels.len(),
                self.columns.len()
            )));
        }
        for ((name, _), column) in self.channels.iter().zip(&self.columns) {
            if column.len() != rows {
                return Err(invalid(format!(
                    "MAT v4: channel `{name}` has {} values for {rows} time points",
                    column.len()
                )));
            }
        }
        Ok(rows)
    }

    /// `data_1` (start and end time, and the constant channels) and `data_2` (time and the
    /// other channels, one column per time point).
    fn write_data<W: Write>(&self, w: &mut W, constant: &[bool], rows: usize) -> io::Result<()> {
        // data_1: (1 + constants) rows × 2 columns: start values, then end values.
        let (start, end) = match (self.time.first(), self.time.last()) {
            (Some(&s), Some(&e)) => (s, e),
            _ => (0.0, 0.0),
        };
        let constants: Vec<f64> = self
            .columns
            .iter()
            .zip(constant)
            .filter(|(_, &c)| c)
            .map(|(column, _)| column[0])
            .collect();
        header(w, "data_1", DOUBLE, 1 + constants.len(), 2)?;
        doubles(w, std::iter::once(start).chain(constants.iter().copied()))?;
        doubles(w, std::iter::once(end).chain(constants.iter().copied()))?;

        // data_2: (1 + trajectories) rows × time points; one column per time point.
        let trajectories: Vec<&[f64]> = self
            .columns
            .iter()
            .zip(constant)
            .filter(|(_, &c)| !c)
            .map(|(column, _)| column.as_slice())
            .collect();
        header(w, "data_2", DOUBLE, 1 + trajectories.len(), rows)?;
        for (row, &t) in self.time.iter().enumerate() {
            doubles(
                w,
                std::iter::once(t).chain(trajectories.iter().map(|c| c[row])),
            )?;
        }
        Ok(())
    }
}
