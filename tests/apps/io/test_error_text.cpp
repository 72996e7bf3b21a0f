/* One-line errors (issue 12, item 4): MRPT's multi-line exception text
 * ("==== MRPT exception ====", Message, Location, call stack) becomes one
 * line, both in oneLineError() and in what runApp() prints for any
 * exception escaping an app. */
#include <gbaram_apps/io/ErrorText.h>
#include <gbaram_apps/run/AppBase.h>
#include <gtest/gtest.h>
#include <mrpt/core/exceptions.h>

#include <algorithm>
#include <stdexcept>
#include <string>

using gbaram_apps::oneLineError;

namespace
{
std::string mrptErrorText(const std::string& msg)
{
	try
	{
		THROW_EXCEPTION(msg);
	}
	catch (const std::exception& e)
	{
		return e.what();
	}
	return {};
}

/** An app whose run() throws what `thrower` throws. */
class ThrowingApp : public gbaram_apps::AppBase
{
   public:
	explicit ThrowingApp(std::function<void()> thrower)
		: AppBase("throwing-app", {"throwing-app", "", ""}), thrower_(std::move(thrower))
	{
	}
	int run() override
	{
		thrower_();
		return 0;
	}

   protected:
	void addOptions(CLI::App&) override {}
	void configure() override {}

   private:
	std::function<void()> thrower_;
};

std::string stderrOf(std::function<void()> thrower, int& rc)
{
	ThrowingApp app(std::move(thrower));
	const char* argv[] = {"throwing-app"};
	testing::internal::CaptureStderr();
	rc = gbaram_apps::runApp(app, 1, argv);
	return testing::internal::GetCapturedStderr();
}
}  // namespace

TEST(ErrorText, MrptExceptionBecomesItsMessage)
{
	const std::string text = mrptErrorText("Assert condition failed: x > 3");
	ASSERT_NE(text.find('\n'), std::string::npos) << "MRPT's text should span lines";
	EXPECT_EQ(oneLineError(text), "Assert condition failed: x > 3");
	// With a context before the banner (a file name), it is kept.
	EXPECT_EQ(oneLineError("data.rawlog: " + text), "data.rawlog: Assert condition failed: x > 3");
	EXPECT_EQ(
		oneLineError("while loading " + text), "while loading: Assert condition failed: x > 3");
}

TEST(ErrorText, PlainTextKeepsItsFirstLine)
{
	EXPECT_EQ(oneLineError("one line"), "one line");
	EXPECT_EQ(oneLineError("\n  first\nsecond\n"), "first");
	EXPECT_EQ(oneLineError(""), "unknown error");
	EXPECT_EQ(oneLineError(std::string("tab\there")), "tab here");
}

TEST(ErrorText, NestedMrptExceptionGivesTheFirstMessage)
{
	const std::string inner = mrptErrorText("inner cause");
	const std::string outer = mrptErrorText("outer context: " + inner);
	EXPECT_EQ(oneLineError(outer), "outer context: inner cause");
}

TEST(ErrorText, RunAppPrintsOneLineForAnyException)
{
	int rc = 0;
	std::string err = stderrOf([] { THROW_EXCEPTION("grid too small"); }, rc);
	EXPECT_EQ(rc, 1);
	EXPECT_EQ(err, "throwing-app: error: grid too small\n");
	err = stderrOf([] { ASSERT_(1 + 1 == 3); }, rc);
	EXPECT_EQ(rc, 1);
	EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
	EXPECT_NE(err.find("Assert condition failed"), std::string::npos) << err;
	err = stderrOf([] { throw std::runtime_error("a\nb"); }, rc);
	EXPECT_EQ(err, "throwing-app: error: a\n");
	err = stderrOf([] { throw 42; }, rc);
	EXPECT_EQ(rc, 1);
	EXPECT_EQ(err, "throwing-app: error: unknown exception\n");
}
