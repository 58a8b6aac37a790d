// `valsalva script`: arguments reach the script untouched, Lua errors give file:line, a traceback and
// exit status 2, valsalva.args prints usage; and the same through State::run_file in this process.
#include "tests/lua/lua_test_util.hpp"

namespace {

TEST(Script, ErrorGivesFileLineTracebackAndStatus2) {
  lt::TempDir dir("script");
  const std::string s = dir.file("boom.lua",
                                 "local function inner()\n"
                                 "  error('boom')\n"
                                 "end\n"
                                 "inner()\n");
  const auto r = lt::run_cli("script " + s);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(s + ":2: boom"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stack traceback:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(s + ":4:"), std::string::npos) << r.err;  // the caller's line in the traceback
}

TEST(Script, ApiErrorPointsAtTheScriptLine) {
  lt::TempDir dir("script");
  const std::string s = dir.file("api.lua", "local x = 1\nvalsalva.deck.load('/nonexistent/deck.k')\n");
  const auto r = lt::run_cli("script " + s);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(s + ":2: valsalva.deck.load"), std::string::npos) << r.err;
}

TEST(Script, SyntaxErrorIsStatus2) {
  lt::TempDir dir("script");
  const std::string s = dir.file("syntax.lua", "local x = \nfunction(\n");
  const auto r = lt::run_cli("script " + s);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(s + ":"), std::string::npos) << r.err;
}

TEST(Script, ArgumentsPassUntouched) {
  lt::TempDir dir("script");
  const std::string s = dir.file("args.lua",
                                 "print('0=' .. arg[0])\n"
                                 "for i = 1, #arg do print(i .. '=' .. arg[i]) end\n"
                                 "print('n=' .. select('#', ...))\n"
                                 "print('first=' .. tostring((...)))\n");
  const auto r = lt::run_cli("script " + s + " --help -x 'two words' --deck=a.k -- last");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "0=" + s + "\n1=--help\n2=-x\n3=two words\n4=--deck=a.k\n5=--\n6=last\nn=6\nfirst=--help\n");
}

TEST(Script, ReturnValueIsTheExitStatus) {
  lt::TempDir dir("script");
  EXPECT_EQ(lt::run_cli("script " + dir.file("r.lua", "return 7\n")).status, 7);
  EXPECT_EQ(lt::run_cli("script " + dir.file("o.lua", "os.exit(5)\n")).status, 5);
  EXPECT_EQ(lt::run_cli("script " + dir.path.string() + "/missing.lua").status, 2);
  const auto none = lt::run_cli("script");
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.err.find("FILE.lua"), std::string::npos);
}

const char* const kArgsScript =
    "local o = valsalva.args({description = 'test of valsalva.args',\n"
    "  {'--deck', metavar = 'DECK', required = true, help = 'the deck'},\n"
    "  {'--goa', type = 'number', required = true, help = 'measured GOA'},\n"
    "  {'--jobs', type = 'integer', default = 2},\n"
    "  {'--method', choices = {'thesis', 'brent'}, default = 'brent'},\n"
    "  {'--list', type = 'numbers', default = {1, 2}},\n"
    "  {'--quiet', type = 'flag'},\n"
    "}, arg)\n"
    "print(o.deck, o.goa, o.jobs, o.method, table.concat(o.list, '/'), o.quiet)\n";

TEST(Script, ArgsParserHelpAndErrors) {
  lt::TempDir dir("script");
  const std::string s = dir.file("opts.lua", kArgsScript);
  const auto ok = lt::run_cli("script " + s + " --deck a.k --goa=0.74 --list 3,4.5 --quiet");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.out, "a.k\t0.74\t2\tbrent\t3/4.5\ttrue\n");
  const auto help = lt::run_cli("script " + s + " --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("usage: valsalva script opts.lua --deck DECK --goa X"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--method thesis|brent"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("(default: brent)"), std::string::npos) << help.out;
  const auto missing = lt::run_cli("script " + s + " --deck a.k");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("missing option --goa"), std::string::npos) << missing.err;
  const auto unknown = lt::run_cli("script " + s + " --deck a.k --goa 1 --jbos 3");
  EXPECT_EQ(unknown.status, 1);
  EXPECT_NE(unknown.err.find("unknown option --jbos; valid options: --deck, --goa, --jobs"), std::string::npos)
      << unknown.err;
  const auto bad = lt::run_cli("script " + s + " --deck a.k --goa 1 --method newton");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("'newton' is not one of thesis, brent"), std::string::npos) << bad.err;
}

TEST(Script, ModulesNextToTheScriptAndShipped) {
  // The shipped modules are found at <exe>/../scripts/lib: the layout of a build folder in the tree.
  lt::TempDir dir("script");
  dir.file("lib/mymod.lua", "return {answer = 42}\n");
  const std::string s = dir.file("use.lua", "print(require('mymod').answer, type(require('c1').brent))\n");
  const auto r = lt::run_cli("script " + s);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "42\tfunction\n");  // c1 comes from the bundled scripts/lib (the source tree's)
}

TEST(Script, InProcessRunFile) {
  lt::TempDir dir("script");
  const std::string s = dir.file("inproc.lua", "x = select('#', ...) .. ':' .. arg[1]\nerror('late')\n");
  valsalva::lua::State st(lt::host_options());
  std::string err;
  int status = -1;
  EXPECT_FALSE(st.run_file(s, {"a", "b"}, &err, &status));
  EXPECT_EQ(lt::global_string(st, "x"), "2:a");
  EXPECT_NE(err.find(s + ":2: late"), std::string::npos) << err;
  EXPECT_NE(err.find("stack traceback"), std::string::npos) << err;
}

}  // namespace
