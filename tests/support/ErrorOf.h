/* gbaram_test — the message of the exception a piece of code must throw. */
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace gbaram_test
{
/** Runs f, which must throw an E (std::runtime_error unless told); returns
 * its what(). If f throws nothing, the test fails and "" is returned; an
 * exception of another type passes through (and fails the test). */
template <class E = std::runtime_error, class F>
std::string errorOf(F&& f)
{
	try
	{
		f();
	}
	catch (const E& e)
	{
		return e.what();
	}
	ADD_FAILURE() << "no exception thrown";
	return {};
}

}  // namespace gbaram_test
