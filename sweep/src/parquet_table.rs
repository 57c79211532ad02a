//! A small typed table and its Parquet file: what sweeps and tuning logs write and read back.
//!
//! Files are written to a temporary name beside the target and renamed when complete, so that a
//! file under its final name is always whole. Nothing here depends on the time or the machine:
//! the same table gives the same bytes.

use std::fs::File;
use std::path::Path;
use std::sync::Arc;

use parquet::basic::{Compression, ConvertedType, LogicalType, Repetition, Type as PhysicalType};
use parquet::data_type::{ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::file::writer::SerializedFileWriter;
use parquet::record::Field;
use parquet::schema::types::Type;

use crate::error::StoreError;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Int,
    Float,
    /// A float that may be missing (null), e.g. a metric of a walk that fell.
    OptFloat,
    Text,
    OptText,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    Int(i64),
    Float(f64),
    OptFloat(Option<f64>),
    Text(String),
    OptText(Option<String>),
}

impl Cell {
    pub fn as_f64(&self) -> Option<f64> {
        match *self {
            Cell::Float(v) | Cell::OptFloat(Some(v)) => Some(v),
            Cell::Int(v) => Some(v as f64),
            _ => None,
        }
    }
    pub fn as_str(&self) -> Option<&str> {
        match self {
            Cell::Text(s) | Cell::OptText(Some(s)) => Some(s),
            _ => None,
        }
    }
    /// Equal, floats compared by their bits (so that NaN equals NaN and -0 differs from 0).
    pub fn same_bits(&self, other: &Cell) -> bool {
        match (self, other) {
            (Cell::Float(a), Cell::Float(b)) => a.to_bits() == b.to_bits(),
            (Cell::OptFloat(a), Cell::OptFloat(b)) => a.map(f64::to_bits) == b.map(f64::to_bits),
            _ => self == other,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub columns: Vec<(String, Kind)>,
    pub rows: Vec<Vec<Cell>>,
    /// Key-value metadata of the file.
    pub metadata: Vec<(String, String)>,
}

impl Table {
    pub fn new(columns: Vec<(String, Kind)>, metadata: Vec<(String, String)>) -> Self {
        Table { columns, rows: Vec::new(), metadata }
    }

    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|(n, _)| n == name)
    }

    pub fn meta(&self, key: &str) -> Option<&str> {
        self.metadata.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }

    /// Writes the table to `path` (temporary file, then rename).
    pub fn write(&self, path: &Path) -> Result<(), StoreError> {
        let partial = ecowalker_io::atomic::PartialFile::reserve(path);
        self.write_to(partial.path())?;
        partial.commit().map_err(|e| StoreError::io(path, e.source))
    }

    fn write_to(&self, path: &Path) -> Result<(), StoreError> {
        let pq = |e| StoreError::parquet(path, e);
        let fields = self
            .columns
            .iter()
            .map(|(name, kind)| {
                let (physical, repetition) = match kind {
                    Kind::Int => (PhysicalType::INT64, Repetition::REQUIRED),
                    Kind::Float => (PhysicalType::DOUBLE, Repetition::REQUIRED),
                    Kind::OptFloat => (PhysicalType::DOUBLE, Repetition::OPTIONAL),
                    Kind::Text => (PhysicalType::BYTE_ARRAY, Repetition::REQUIRED),
                    Kind::OptText => (PhysicalType::BYTE_ARRAY, Repetition::OPTIONAL),
                };
                let mut b = Type::primitive_type_builder(name, physical).with_repetition(repetition);
                if physical == PhysicalType::BYTE_ARRAY {
                    b = b.with_logical_type(Some(LogicalType::String)).with_converted_type(ConvertedType::UTF8);
                }
                b.build().map(Arc::new)
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(pq)?;
        let schema = Type::group_type_builder("schema").with_fields(fields).build().map_err(pq)?;
        let metadata = self.metadata.iter().map(|(k, v)| KeyValue::new(k.clone(), v.clone())).collect();
        let props = WriterProperties::builder()
            .set_compression(Compression::SNAPPY)
            .set_key_value_metadata(Some(metadata))
            .build();
        let file = File::create(path).map_err(|e| StoreError::io(path, e))?;
        let mut writer = SerializedFileWriter::new(file, Arc::new(schema), Arc::new(props)).map_err(pq)?;
        let mut group = writer.next_row_group().map_err(pq)?;
        let mut index = 0;
        while let Some(mut column) = group.next_column().map_err(pq)? {
            let kind = self.columns[index].1;
            let cells = self.rows.iter().map(|r| &r[index]);
            match kind {
                Kind::Int => {
                    let v: Vec<i64> = cells.map(|c| if let Cell::Int(x) = c { *x } else { 0 }).collect();
                    column.typed::<Int64Type>().write_batch(&v, None, None).map_err(pq)?;
                }
                Kind::Float | Kind::OptFloat => {
                    let opt: Vec<Option<f64>> = cells
                        .map(|c| match *c {
                            Cell::Float(x) => Some(x),
                            Cell::OptFloat(x) => x,
                            _ => None,
                        })
                        .collect();
                    let values: Vec<f64> = opt.iter().flatten().copied().collect();
                    let levels: Vec<i16> = opt.iter().map(|x| x.is_some() as i16).collect();
                    let def = (kind == Kind::OptFloat).then_some(levels.as_slice());
                    column.typed::<DoubleType>().write_batch(&values, def, None).map_err(pq)?;
                }
                Kind::Text | Kind::OptText => {
                    let opt: Vec<Option<&str>> = cells.map(Cell::as_str).collect();
                    let values: Vec<ByteArray> = opt.iter().flatten().map(|s| ByteArray::from(*s)).collect();
                    let levels: Vec<i16> = opt.iter().map(|x| x.is_some() as i16).collect();
                    let def = (kind == Kind::OptText).then_some(levels.as_slice());
                    column.typed::<ByteArrayType>().write_batch(&values, def, None).map_err(pq)?;
                }
            }
            column.close().map_err(pq)?;
            index += 1;
        }
        group.close().map_err(pq)?;
        writer.close().map_err(pq)?;
        Ok(())
    }

    /// Reads a table written by [`Table::write`].
    pub fn read(path: &Path) -> Result<Table, StoreError> {
        let pq = |e| StoreError::parquet(path, e);
        let file = File::open(path).map_err(|e| StoreError::io(path, e))?;
        let reader = SerializedFileReader::new(file).map_err(pq)?;
        let meta = reader.metadata().file_metadata();
        let metadata = meta
            .key_value_metadata()
            .map(|kv| kv.iter().map(|k| (k.key.clone(), k.value.clone().unwrap_or_default())).collect())
            .unwrap_or_default();
        let columns = meta
            .schema_descr()
            .columns()
            .iter()
            .map(|c| {
                let optional = c.self_type().get_basic_info().repetition() == Repetition::OPTIONAL;
                let kind = match (c.physical_type(), optional) {
                    (PhysicalType::INT64, false) => Kind::Int,
                    (PhysicalType::DOUBLE, false) => Kind::Float,
                    (PhysicalType::DOUBLE, true) => Kind::OptFloat,
                    (PhysicalType::BYTE_ARRAY, false) => Kind::Text,
                    (PhysicalType::BYTE_ARRAY, true) => Kind::OptText,
                    (t, _) => {
                        return Err(StoreError::format(path, format!("column {}: unexpected type {t}", c.name())));
                    }
                };
                Ok((c.name().to_string(), kind))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let mut rows = Vec::new();
        for row in reader.get_row_iter(None).map_err(pq)? {
            let row = row.map_err(pq)?;
            let cells = row
                .get_column_iter()
                .zip(&columns)
                .map(|((_, field), (name, kind))| match (kind, field) {
                    (Kind::Int, Field::Long(v)) => Ok(Cell::Int(*v)),
                    (Kind::Float, Field::Double(v)) => Ok(Cell::Float(*v)),
                    (Kind::OptFloat, Field::Double(v)) => Ok(Cell::OptFloat(Some(*v))),
                    (Kind::OptFloat, Field::Null) => Ok(Cell::OptFloat(None)),
                    (Kind::Text, Field::Str(s)) => Ok(Cell::Text(s.clone())),
                    (Kind::OptText, Field::Str(s)) => Ok(Cell::OptText(Some(s.clone()))),
                    (Kind::OptText, Field::Null) => Ok(Cell::OptText(None)),
                    (_, f) => Err(StoreError::format(path, format!("column {name}: unexpected value {f}"))),
                })
                .collect::<Result<Vec<_>, _>>()?;
            rows.push(cells);
        }
        Ok(Table { columns, rows, metadata })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_with_nulls_and_metadata() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.parquet");
        let mut t = Table::new(
            vec![
                ("id".into(), Kind::Int),
                ("springs.k_sol_n_per_mm".into(), Kind::Float),
                ("speed_mps".into(), Kind::OptFloat),
                ("outcome".into(), Kind::Text),
                ("error".into(), Kind::OptText),
            ],
            vec![("spec_hash".into(), "abc".into())],
        );
        t.rows.push(vec![
            Cell::Int(0),
            Cell::Float(4.5),
            Cell::OptFloat(Some(0.53)),
            Cell::Text("walked".into()),
            Cell::OptText(None),
        ]);
        t.rows.push(vec![
            Cell::Int(1),
            Cell::Float(-0.0),
            Cell::OptFloat(None),
            Cell::Text("fell".into()),
            Cell::OptText(Some("no cycles".into())),
        ]);
        t.write(&path).unwrap();
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1, "no temporary file left");
        let back = Table::read(&path).unwrap();
        assert_eq!(back.columns, t.columns);
        assert_eq!(back.meta("spec_hash"), Some("abc"));
        assert!(back.rows.iter().flatten().zip(t.rows.iter().flatten()).all(|(a, b)| a.same_bits(b)));
        let again = dir.path().join("u.parquet");
        t.write(&again).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), std::fs::read(&again).unwrap(), "same table, same bytes");
    }
}
