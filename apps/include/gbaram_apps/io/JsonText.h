/* gbaram_apps — the JSON files the apps write (summary.json, live.json,
 * lag.json) through nlohmann-json: keys in the order they are set, one
 * `"key": value` per line, and numbers rounded as the figures are meant
 * (a lag to the microsecond, a duration to 6 significant digits). */
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace gbaram_apps
{
/** A JSON object that keeps its keys in insertion order. */
using Json = nlohmann::ordered_json;

/** `j` as written to a file: indented by 2, ending with a newline. */
std::string jsonText(const Json& j);

/** `v` with `decimals` digits after the point (printf "%.Nf"), as a number. */
double roundedFixed(double v, int decimals);

/** `v` to `digits` significant digits (printf "%.Ng"), as a number. */
double roundedSignificant(double v, int digits);

}  // namespace gbaram_apps
