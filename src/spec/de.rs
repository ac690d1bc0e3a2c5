//! A serde deserializer over [`Node`] trees, so every type error, missing
//! key and unknown key is reported at the node that caused it, and
//! [`Spanned`] values keep their position for later checks.

use super::yaml::{Node, NodeValue};
use crate::error::did_you_mean;
use crate::source::{ScalarStyle, Span};
use schemars::JsonSchema;
use serde::de::{self, DeserializeSeed, IntoDeserializer, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer};
use std::fmt;

/// A deserialization failure, with the node it happened at.
#[derive(Debug)]
pub struct DeError {
    /// What is wrong.
    pub message: String,
    /// What would be valid.
    pub hint: Option<String>,
    /// Where.
    pub span: Option<Span>,
}

impl fmt::Display for DeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for DeError {}

impl de::Error for DeError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        DeError {
            message: msg.to_string(),
            hint: None,
            span: None,
        }
    }

    fn invalid_type(unexp: de::Unexpected<'_>, exp: &dyn de::Expected) -> Self {
        let exp = match exp.to_string().as_str() {
            "u8" | "u16" | "u32" | "u64" | "usize" => "a whole number (0 or more)".to_string(),
            "i8" | "i16" | "i32" | "i64" | "isize" => "a whole number".to_string(),
            "f32" | "f64" => "a number".to_string(),
            "a sequence" => "a list".to_string(),
            "a string" => "text".to_string(),
            "an array of length 2" => "a list of 2 numbers".to_string(),
            "an array of length 3" => "a list of 3 numbers".to_string(),
            other => other.to_string(),
        };
        DeError {
            message: format!("wrong type: expected {exp}, found {unexp}"),
            hint: None,
            span: None,
        }
    }

    fn unknown_field(field: &str, expected: &'static [&'static str]) -> Self {
        let valid = expected
            .iter()
            .map(|k| format!("`{k}`"))
            .collect::<Vec<_>>()
            .join(", ");
        let hint = match did_you_mean(field, expected.iter().copied()) {
            Some(d) => format!("{d} valid keys here: {valid}"),
            None => format!("valid keys here: {valid}"),
        };
        DeError {
            message: format!("unknown key `{field}`"),
            hint: Some(hint),
            span: None,
        }
    }

    fn unknown_variant(variant: &str, expected: &'static [&'static str]) -> Self {
        let valid = expected
            .iter()
            .map(|k| format!("`{k}`"))
            .collect::<Vec<_>>()
            .join(", ");
        let hint = match did_you_mean(variant, expected.iter().copied()) {
            Some(d) => format!("{d} valid values: {valid}"),
            None => format!("valid values: {valid}"),
        };
        DeError {
            message: format!("unknown value `{variant}`"),
            hint: Some(hint),
            span: None,
        }
    }

    fn missing_field(field: &'static str) -> Self {
        DeError {
            message: format!("missing key `{field}`"),
            hint: None,
            span: None,
        }
    }
}

trait AtSpan<T> {
    fn at(self, span: Span) -> Result<T, DeError>;
}

impl<T> AtSpan<T> for Result<T, DeError> {
    fn at(self, span: Span) -> Result<T, DeError> {
        self.map_err(|mut e| {
            e.span.get_or_insert(span);
            e
        })
    }
}

/// Deserializes a value of type `T` from a node.
pub fn from_node<'de, T: Deserialize<'de>>(node: &'de Node) -> Result<T, DeError> {
    T::deserialize(NodeDe(node))
}

const SPANNED: &str = "$monologue::Spanned";
const SPANNED_FIELDS: &[&str] = &["$span", "$value"];

/// A value with the span of the YAML node it came from.
#[derive(Clone, Debug)]
pub struct Spanned<T> {
    /// Where the value was written.
    pub span: Span,
    pub value: T,
}

impl<T> Spanned<T> {
    /// Wraps a value with a span.
    pub fn new(span: Span, value: T) -> Self {
        Spanned { span, value }
    }
}

impl<T> std::ops::Deref for Spanned<T> {
    type Target = T;
    fn deref(&self) -> &T {
        &self.value
    }
}

impl<T: JsonSchema> JsonSchema for Spanned<T> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        T::schema_name()
    }
    fn json_schema(generator: &mut schemars::SchemaGenerator) -> schemars::Schema {
        T::json_schema(generator)
    }
    fn inline_schema() -> bool {
        true
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Spanned<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T>(std::marker::PhantomData<T>);
        impl<'de, T: Deserialize<'de>> Visitor<'de> for V<T> {
            type Value = Spanned<T>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a value")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Spanned<T>, A::Error> {
                let _: Option<String> = map.next_key()?;
                let raw: (u32, usize, usize, u8) = map.next_value()?;
                let _: Option<String> = map.next_key()?;
                let value: T = map.next_value()?;
                let style = match raw.3 {
                    1 => ScalarStyle::SingleQuoted,
                    2 => ScalarStyle::DoubleQuoted,
                    3 => ScalarStyle::Literal,
                    4 => ScalarStyle::Folded,
                    _ => ScalarStyle::Plain,
                };
                let span = Span {
                    file: crate::source::FileId(raw.0),
                    start: raw.1,
                    end: raw.2,
                    style,
                };
                Ok(Spanned { span, value })
            }
        }
        d.deserialize_struct(SPANNED, SPANNED_FIELDS, V(std::marker::PhantomData))
    }
}

/// The deserializer for one node.
#[derive(Clone, Copy)]
struct NodeDe<'a>(&'a Node);

impl<'a> NodeDe<'a> {
    fn scalar(&self) -> Option<&'a str> {
        self.0.as_str()
    }

    fn plain(&self) -> bool {
        self.0.span.style == ScalarStyle::Plain
    }

    fn unexpected(&self) -> de::Unexpected<'a> {
        match &self.0.value {
            NodeValue::Scalar(_) if self.0.is_null() => de::Unexpected::Unit,
            NodeValue::Scalar(s) => de::Unexpected::Str(s),
            NodeValue::Seq(_) => de::Unexpected::Seq,
            NodeValue::Map(_) => de::Unexpected::Map,
            NodeValue::Remove => de::Unexpected::Other("`!remove`"),
        }
    }

    fn int<V: Visitor<'a>>(self, visitor: V) -> Result<V::Value, DeError> {
        if let (Some(s), true) = (self.scalar(), self.plain()) {
            let t = s.replace('_', "");
            if let Ok(i) = t.parse::<i64>() {
                return visitor.visit_i64(i);
            }
            if let Ok(u) = t.parse::<u64>() {
                return visitor.visit_u64(u);
            }
        }
        Err(de::Error::invalid_type(self.unexpected(), &visitor))
    }
}

impl<'de> Deserializer<'de> for NodeDe<'de> {
    type Error = DeError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let span = self.0.span;
        match &self.0.value {
            NodeValue::Scalar(s) => {
                if !self.plain() {
                    return visitor.visit_borrowed_str(s).at(span);
                }
                if self.0.is_null() {
                    return visitor.visit_unit().at(span);
                }
                match s.as_str() {
                    "true" | "True" | "TRUE" => return visitor.visit_bool(true).at(span),
                    "false" | "False" | "FALSE" => return visitor.visit_bool(false).at(span),
                    _ => {}
                }
                if let Ok(i) = s.parse::<i64>() {
                    return visitor.visit_i64(i).at(span);
                }
                if s.chars().any(|c| c.is_ascii_digit())
                    && let Ok(f) = s.parse::<f64>()
                {
                    return visitor.visit_f64(f).at(span);
                }
                visitor.visit_borrowed_str(s).at(span)
            }
            NodeValue::Seq(items) => visitor.visit_seq(Seq { items, i: 0 }).at(span),
            NodeValue::Map(entries) => visitor
                .visit_map(Map {
                    entries,
                    i: 0,
                    value: None,
                })
                .at(span),
            NodeValue::Remove => Err(de::Error::invalid_type(self.unexpected(), &visitor)).at(span),
        }
    }

    fn deserialize_bool<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let span = self.0.span;
        match (self.scalar(), self.plain()) {
            (Some("true" | "True" | "TRUE"), true) => visitor.visit_bool(true).at(span),
            (Some("false" | "False" | "FALSE"), true) => visitor.visit_bool(false).at(span),
            _ => Err(DeError {
                message: format!(
                    "wrong type: expected true or false, found {}",
                    self.unexpected()
                ),
                hint: None,
                span: Some(span),
            }),
        }
    }

    fn deserialize_i64<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let span = self.0.span;
        self.int(visitor).at(span)
    }
    fn deserialize_i32<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_i64(visitor)
    }
    fn deserialize_i16<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_i64(visitor)
    }
    fn deserialize_i8<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_i64(visitor)
    }
    fn deserialize_u64<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_i64(visitor)
    }
    fn deserialize_u32<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_i64(visitor)
    }
    fn deserialize_u16<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_i64(visitor)
    }
    fn deserialize_u8<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_i64(visitor)
    }

    fn deserialize_f64<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let span = self.0.span;
        if let (Some(s), true) = (self.scalar(), self.plain())
            && let Ok(f) = s.replace('_', "").parse::<f64>()
        {
            return visitor.visit_f64(f).at(span);
        }
        Err(de::Error::invalid_type(self.unexpected(), &visitor)).at(span)
    }
    fn deserialize_f32<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_f64(visitor)
    }

    fn deserialize_str<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let span = self.0.span;
        match &self.0.value {
            NodeValue::Scalar(s) if !self.0.is_null() || !self.plain() => {
                visitor.visit_borrowed_str(s).at(span)
            }
            _ => Err(de::Error::invalid_type(self.unexpected(), &visitor)).at(span),
        }
    }
    fn deserialize_string<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }
    fn deserialize_char<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }
    fn deserialize_identifier<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }
    fn deserialize_bytes<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }
    fn deserialize_byte_buf<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        if self.0.is_null() {
            visitor.visit_none()
        } else {
            visitor.visit_some(self)
        }
    }

    fn deserialize_unit<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        if self.0.is_null() {
            visitor.visit_unit()
        } else {
            Err(de::Error::invalid_type(self.unexpected(), &visitor)).at(self.0.span)
        }
    }
    fn deserialize_unit_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        visitor: V,
    ) -> Result<V::Value, DeError> {
        self.deserialize_unit(visitor)
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        visitor: V,
    ) -> Result<V::Value, DeError> {
        visitor.visit_newtype_struct(self)
    }

    fn deserialize_seq<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let span = self.0.span;
        match &self.0.value {
            NodeValue::Seq(items) => visitor.visit_seq(Seq { items, i: 0 }).at(span),
            _ => Err(de::Error::invalid_type(self.unexpected(), &visitor)).at(span),
        }
    }
    fn deserialize_tuple<V: Visitor<'de>>(
        self,
        _len: usize,
        visitor: V,
    ) -> Result<V::Value, DeError> {
        self.deserialize_seq(visitor)
    }
    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _len: usize,
        visitor: V,
    ) -> Result<V::Value, DeError> {
        self.deserialize_seq(visitor)
    }

    fn deserialize_map<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let span = self.0.span;
        match &self.0.value {
            NodeValue::Map(entries) => visitor
                .visit_map(Map {
                    entries,
                    i: 0,
                    value: None,
                })
                .at(span),
            _ if self.0.is_null() => visitor
                .visit_map(Map {
                    entries: &[],
                    i: 0,
                    value: None,
                })
                .at(span),
            _ => Err(de::Error::invalid_type(self.unexpected(), &visitor)).at(span),
        }
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, DeError> {
        if name == SPANNED {
            return visitor.visit_map(SpannedAccess {
                node: self.0,
                state: 0,
            });
        }
        self.deserialize_map(visitor)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, DeError> {
        let span = self.0.span;
        match &self.0.value {
            NodeValue::Scalar(s) => visitor.visit_enum(s.as_str().into_deserializer()).at(span),
            NodeValue::Map(entries) if entries.len() == 1 => {
                visitor.visit_enum(Enum { entry: &entries[0] }).at(span)
            }
            _ => Err(de::Error::invalid_type(self.unexpected(), &visitor)).at(span),
        }
    }

    fn deserialize_ignored_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        visitor.visit_unit()
    }
}

struct Seq<'a> {
    items: &'a [Node],
    i: usize,
}

impl<'de> SeqAccess<'de> for Seq<'de> {
    type Error = DeError;
    fn next_element_seed<T: DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, DeError> {
        match self.items.get(self.i) {
            None => Ok(None),
            Some(node) => {
                self.i += 1;
                seed.deserialize(NodeDe(node)).at(node.span).map(Some)
            }
        }
    }
    fn size_hint(&self) -> Option<usize> {
        Some(self.items.len() - self.i)
    }
}

struct Map<'a> {
    entries: &'a [(Node, Node)],
    i: usize,
    value: Option<&'a Node>,
}

impl<'de> MapAccess<'de> for Map<'de> {
    type Error = DeError;
    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, DeError> {
        match self.entries.get(self.i) {
            None => Ok(None),
            Some((k, v)) => {
                self.i += 1;
                self.value = Some(v);
                seed.deserialize(NodeDe(k)).at(k.span).map(Some)
            }
        }
    }
    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, DeError> {
        let node = self
            .value
            .take()
            .ok_or_else(|| de::Error::custom("value without a key"))?;
        seed.deserialize(NodeDe(node)).at(node.span)
    }
}

struct Enum<'a> {
    entry: &'a (Node, Node),
}

impl<'de> de::EnumAccess<'de> for Enum<'de> {
    type Error = DeError;
    type Variant = NodeDe<'de>;
    fn variant_seed<V: DeserializeSeed<'de>>(
        self,
        seed: V,
    ) -> Result<(V::Value, NodeDe<'de>), DeError> {
        let key = &self.entry.0;
        let v = seed.deserialize(NodeDe(key)).at(key.span)?;
        Ok((v, NodeDe(&self.entry.1)))
    }
}

impl<'de> de::VariantAccess<'de> for NodeDe<'de> {
    type Error = DeError;
    fn unit_variant(self) -> Result<(), DeError> {
        Ok(())
    }
    fn newtype_variant_seed<T: DeserializeSeed<'de>>(self, seed: T) -> Result<T::Value, DeError> {
        seed.deserialize(self)
    }
    fn tuple_variant<V: Visitor<'de>>(self, _len: usize, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_seq(visitor)
    }
    fn struct_variant<V: Visitor<'de>>(
        self,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, DeError> {
        self.deserialize_map(visitor)
    }
}

struct SpannedAccess<'a> {
    node: &'a Node,
    state: u8,
}

impl<'de> MapAccess<'de> for SpannedAccess<'de> {
    type Error = DeError;
    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, DeError> {
        let key = match self.state {
            0 => SPANNED_FIELDS[0],
            1 => SPANNED_FIELDS[1],
            _ => return Ok(None),
        };
        seed.deserialize(key.into_deserializer()).map(Some)
    }
    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, DeError> {
        self.state += 1;
        if self.state == 1 {
            let s = self.node.span;
            let style = match s.style {
                ScalarStyle::Plain => 0u8,
                ScalarStyle::SingleQuoted => 1,
                ScalarStyle::DoubleQuoted => 2,
                ScalarStyle::Literal => 3,
                ScalarStyle::Folded => 4,
            };
            let tuple = (s.file.0, s.start, s.end, style);
            seed.deserialize(TupleDe(tuple))
        } else {
            seed.deserialize(NodeDe(self.node)).at(self.node.span)
        }
    }
}

struct TupleDe((u32, usize, usize, u8));

impl<'de> Deserializer<'de> for TupleDe {
    type Error = DeError;
    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let (a, b, c, d) = self.0;
        let items = [a as u64, b as u64, c as u64, d as u64];
        visitor.visit_seq(de::value::SeqDeserializer::new(items.into_iter()))
    }
    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf option unit unit_struct newtype_struct seq tuple
        tuple_struct map struct enum identifier ignored_any
    }
}
