// The [training] table of a configuration: every TrainParams field (learning/train_params.h),
// read from --config files and written, resolved, into each run folder's config.toml.
#pragma once

#include <map>
#include <string>
#include <vector>
#include <toml++/toml.h>

#include "learning/train_params.h"

namespace crawlerlab::cli {

// The [training] table (arch, centers, seed and every protocol parameter).
toml::table to_toml(const TrainParams& p);
// Overrides the fields present in `t`; throws UsageError naming `where.field` for unknown
// fields, wrong types or an unknown architecture.
void apply_toml(const toml::table& t, TrainParams& p, const std::string& where = "training");
// The whole document of a train run: command = "train", [crawler] and [training].
toml::table train_config_document(const TrainParams& p);
// Reads a train configuration document (both tables optional) into `p`.
void apply_train_document(const toml::table& doc, TrainParams& p, const std::string& where);
// Names of the numeric [training] fields (each is also a command-line option, _ as -).
std::vector<std::string> train_field_names();
// Sets numeric field `field` from the command-line text `value`; throws UsageError naming
// `option` when the value has the wrong type.
void apply_override(TrainParams& p, const std::string& field, const std::string& value, const std::string& option);
// The option (or config field) that sets each field named by validate(TrainParams).
const std::map<std::string, std::string>& train_options();

}  // namespace crawlerlab::cli
