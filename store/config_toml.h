// Configurations as TOML, driven by the field tables (engine/fields.h): every run writes its
// resolved configuration next to its results, --config files and video specs use the same
// fields, and command-line options are read as TOML values so that a number means the same
// everywhere.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <toml++/toml.h>

#include "engine/fields.h"
#include "engine/params.h"
#include "learning/train_params.h"

namespace crawlerlab {

// Reads a TOML value as T (bool, an integer type, double or std::string); throws InputError
// naming `name` ("table.field") when the node holds another type or is out of T's range.
template <class T>
T toml_value(const toml::node& n, const std::string& name);

// Parses a TOML file; throws InputError "<option>: <file>:<line>: <why>" on syntax errors.
toml::table parse_toml_file(const std::filesystem::path& path, const std::string& option);
// Parses TOML text read from `source` (a file name, for messages); throws InputError as above.
toml::table parse_toml_text(std::string_view text, const std::string& source, const std::string& option);
// Serialises a table as TOML text.
std::string toml_text(const toml::table& t);
// Inserts `v` under `key`: an integer up to INT64_MAX, else its decimal string.
void insert_u64(toml::table& t, std::string_view key, std::uint64_t v);

// Sets the field `f` of `s` from `node`; throws InputError naming `name` for a wrong type.
template <class S>
void set_field(S& s, const Field<S>& f, const toml::node& node, const std::string& name);
// Sets field `f` from the text of a command-line option, read as one TOML value; throws
// InputError naming `option`.
template <class S>
void set_field_from_text(S& s, const Field<S>& f, const std::string& text, const std::string& option);

// The [crawler] table of a configuration (wavelength written resolved: N, not 0).
toml::table to_toml(const CrawlerParams& p);
// Overrides the fields present in `t`; throws InputError naming `where.field` for unknown
// fields, wrong types or values out of range.
void apply_toml(const toml::table& t, CrawlerParams& p, const std::string& where = "crawler");
// The [training] table: arch and every field of train_fields().
toml::table to_toml(const TrainParams& p);
// Overrides the fields present in `t` (a [training] table); throws InputError as above.
void apply_toml(const toml::table& t, TrainParams& p, const std::string& where = "training");
// The whole document of a train run: command = "train", [crawler] and [training].
toml::table train_config_document(const TrainParams& p);
// Reads a train configuration document into `p`. With `complete`, [training] must name the
// architecture (and K for cc, cc-hive): a run's own config.toml always does.
void apply_train_document(const toml::table& doc, TrainParams& p, const std::string& where, bool complete = false);
// The option, or else the configuration field, that sets the field named by `err`.
std::string option_for(const FieldError& err);

}  // namespace crawlerlab
