/* gbaram_apps — option values on the command lines (CLI11), checked the
 * same way in every app. The parse* functions throw std::invalid_argument
 * "<opt>: expected ..., got '<v>'"; addParsedOption() turns that into a
 * CLI11 parse error, which the app base reports as a usage error (exit 2). */
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace gbaram_apps
{
/** "on"/"true"/"1" or "off"/"false"/"0". */
bool parseOnOffArg(const std::string& v, const std::string& opt);

/** A non-negative base-10 integer that fits in 64 bits. */
uint64_t parseUnsignedArg(const std::string& v, const std::string& opt);

/** A finite number > 0; `what` names it in the message ("seconds"). */
double parsePositiveArg(const std::string& v, const std::string& opt, const std::string& what);

/** A finite number >= 0. */
double parseNonNegativeArg(const std::string& v, const std::string& opt);

/** Adds the option `name` (one long name, e.g. "--seed") taking one value:
 * `parse(text)` gives what is stored in `target` (a T or an optional<T>);
 * a std::invalid_argument from it becomes a CLI::ValidationError with the
 * same message. `typeName` is shown in --help ("N", "X,Y"). */
template <class Target, class Parse>
CLI::Option* addParsedOption(
	CLI::App& app, const std::string& name, Target& target, const std::string& typeName,
	const std::string& help, Parse parse)
{
	auto* opt = app.add_option_function<std::string>(
		name,
		[&target, parse](const std::string& v) {
		try
		{
			target = parse(v);
		}
		catch (const std::invalid_argument& e)
		{
			throw CLI::ValidationError(e.what());
		}
		},
		help);
	return opt->type_name(typeName);
}

/** --name N: parseUnsignedArg. */
template <class Target>
CLI::Option* addUnsignedOption(
	CLI::App& app, const std::string& name, Target& target, const std::string& help)
{
	return addParsedOption(app, name, target, "N", help, [name](const std::string& v) {
		return parseUnsignedArg(v, name);
	});
}

/** --name on|off: parseOnOffArg. */
template <class Target>
CLI::Option* addOnOffOption(
	CLI::App& app, const std::string& name, Target& target, const std::string& help)
{
	return addParsedOption(app, name, target, "on|off", help, [name](const std::string& v) {
		return parseOnOffArg(v, name);
	});
}

/** --name S: parsePositiveArg (`what` as there). */
template <class Target>
CLI::Option* addPositiveOption(
	CLI::App& app, const std::string& name, Target& target, const std::string& typeName,
	const std::string& what, const std::string& help)
{
	return addParsedOption(app, name, target, typeName, help, [name, what](const std::string& v) {
		return parsePositiveArg(v, name, what);
	});
}

/** --name TEXT into a string that must not be empty. */
CLI::Option* addTextOption(
	CLI::App& app, const std::string& name, std::string& target, const std::string& typeName,
	const std::string& help);

}  // namespace gbaram_apps
