// ProgressPrinter's throttle with an injected clock: a log gets one line per `everySeconds` (the
// first one interval after the start), stamped with the elapsed time; a terminal gets rewrites at most every
// `terminalSeconds`, finished items at once, and one closing newline.
#include "lsgrain/progress_printer.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace {

struct Capture {
    std::FILE* f = std::tmpfile();
    ~Capture() { std::fclose(f); }
    std::string text() const
    {
        std::fflush(f);
        std::rewind(f);
        std::string s;
        char buf[512];
        for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
        return s;
    }
};

std::vector<std::string> lines(const std::string& s)
{
    std::vector<std::string> out;
    std::size_t a = 0;
    for (std::size_t b; (b = s.find('\n', a)) != std::string::npos; a = b + 1) out.push_back(s.substr(a, b - a));
    return out;
}

}  // namespace

TEST_CASE("progress printer: a log gets one stamped line per interval", "[progress]")
{
    Capture out;
    double now = 1000.0;  // the clock's origin is arbitrary: stamps count from the printer's making
    lsgrain::ProgressPrinter p(out.f, false, {10.0, 0.2, "lsgrain: "}, [&now] { return now; });
    std::vector<bool> printed;
    // A report every 0.5 s for 35 s: lines at 10, 20, 30 s (each >= 10 s after the last or the start).
    for (int k = 0; k <= 70; ++k, now += 0.5) printed.push_back(p.show("shear, eps1 " + std::to_string(k)));
    p.finish();  // a log has no open line: no newline added
    const std::vector<std::string> l = lines(out.text());
    REQUIRE(l.size() == 3);
    CHECK(l[0] == "lsgrain: [0:00:10] shear, eps1 20");
    CHECK(l[1] == "lsgrain: [0:00:20] shear, eps1 40");
    CHECK(l[2] == "lsgrain: [0:00:30] shear, eps1 60");
    CHECK_FALSE(printed[0]);   // a command shorter than one interval prints nothing in a log
    CHECK_FALSE(printed[19]);  // 9.5 s after the start
    CHECK(printed[20]);
    CHECK(out.text().find('\r') == std::string::npos);
    CHECK(out.text().find('\033') == std::string::npos);
}

TEST_CASE("progress printer: an urgent line in a log keeps the spacing; 0 s means no lines", "[progress]")
{
    Capture out;
    double now = 0.0;
    lsgrain::ProgressPrinter p(out.f, false, {60.0, 0.2, ""}, [&now] { return now; });
    CHECK_FALSE(p.show("first"));
    now = 59.9;
    CHECK_FALSE(p.show("item done", true));  // urgent skips a terminal's throttle, not a log's
    now = 3725.0;  // 1 h 2 min 5 s
    CHECK(p.show("later"));
    CHECK(lines(out.text()).back() == "[1:02:05] later");

    Capture none;
    lsgrain::ProgressPrinter off(none.f, false, {0.0, 0.2, ""}, [&now] { return now; });
    CHECK_FALSE(off.show("never"));
    CHECK(none.text().empty());
}

TEST_CASE("progress printer: a terminal line is rewritten, throttled, and closed once", "[progress]")
{
    Capture out;
    double now = 0.0;
    lsgrain::ProgressPrinter p(out.f, true, {60.0, 0.2, "ignored on a terminal: "}, [&now] { return now; });
    CHECK(p.show("a"));
    now = 0.1;
    CHECK_FALSE(p.show("b"));      // 0.1 s < 0.2 s
    CHECK(p.show("c done", true)); // a finished item shows at once
    now = 0.35;
    CHECK(p.show("d"));            // 0.25 s after the last
    p.finish();
    p.finish();                    // one newline however often
    CHECK(out.text() == "\r\033[Ka\r\033[Kc done\r\033[Kd\n");
}

TEST_CASE("progress printer: the callback shows the progress text, or one made from the fields", "[progress]")
{
    Capture out;
    double now = 0.0;
    lsgrain::ProgressPrinter p(out.f, false, {1.0, 0.2, ""}, [&now] { return now; });
    lsgrain::Callbacks cb;
    cb.progress = p.callback();
    now = 1.0;
    cb.report({"shear", "", 2.5, 5.0, "% axial strain", 12.2, ""});
    now = 2.0;
    cb.report({"shear", "", 3.0, 5.0, "% axial strain", -1, "shear, eps1 0.03, 100 steps/s"});
    const std::vector<std::string> l = lines(out.text());
    REQUIRE(l.size() == 2);
    CHECK(l[0] == "[0:00:01] shear 2.5 of 5 % axial strain, 13 s left");
    CHECK(l[1] == "[0:00:02] shear, eps1 0.03, 100 steps/s");
}
