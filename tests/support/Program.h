/* gbaram_test — running one of the built programs as a user would, and
 * what it printed and returned. */
#pragma once

#include "Files.h"

#include <cstdlib>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace gbaram_test
{
/** What a program run gave: its exit status (128 + signal if killed, -1 if
 * it could not be run), its stdout and its stderr. */
struct ProgramResult
{
	int code = -1;
	std::string out, err;
};

/** GBARAM_BINARY_DIR/<rel> (e.g. "apps/gbaram-slam"). */
inline std::string programPath(const std::string& rel)
{
	return std::string(GBARAM_BINARY_DIR) + "/" + rel;
}

/** `s` quoted for /bin/sh. */
inline std::string shellQuoted(const std::string& s)
{
	std::string q = "'";
	for (const char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
	return q + "'";
}

/** Runs `program` (a path) with `args`; stdout and stderr go through files
 * in the folder `scratch`. */
inline ProgramResult runProgram(
	const std::string& program, const std::vector<std::string>& args, const std::string& scratch)
{
	const std::string out = scratch + "/program.out", err = scratch + "/program.err";
	std::string cmd = shellQuoted(program);
	for (const auto& a : args) cmd += " " + shellQuoted(a);
	cmd += " > " + shellQuoted(out) + " 2> " + shellQuoted(err) + " < /dev/null";
	const int st = std::system(cmd.c_str());
	ProgramResult r;
	if (st != -1 && WIFEXITED(st))
		r.code = WEXITSTATUS(st);
	else if (st != -1 && WIFSIGNALED(st))
		r.code = 128 + WTERMSIG(st);
	r.out = readFile(out);
	r.err = readFile(err);
	return r;
}

}  // namespace gbaram_test
