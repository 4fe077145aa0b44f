// Dictionary reader and writer: OpenFOAM syntax, typed look-up, and errors that name
// file, line and keyword.
#include "nami/dictionary/DictionaryReader.hpp"
#include "nami/dictionary/DictionaryWriter.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace nami;

namespace {

std::unique_ptr<Dictionary> parse(const std::string& text, const std::string& base = ".") {
    return parseDictionary(text, "system/testDict", base);
}

// The InputError message from parsing 'text', or "" if it parsed.
std::string parseError(const std::string& text, const std::string& base = ".") {
    try {
        parse(text, base);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string tempDir(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / ("nami_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

void writeFile(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
}

} // namespace

TEST(Dictionary, ReadsOpenFoamControlDict) {
    auto d =
        readDictionary(std::string(NAMI_TEST_DATA) + "/openfoam/controlDict", "system/controlDict");
    EXPECT_EQ(d->get<std::string>("application"), "interFoam");
    EXPECT_DOUBLE_EQ(d->get<double>("deltaT"), 0.001);
    EXPECT_DOUBLE_EQ(d->get<double>("writeInterval"), 0.05);
    EXPECT_EQ(d->get<int>("writePrecision"), 6);
    EXPECT_TRUE(d->get<bool>("runTimeModifiable"));
    EXPECT_FALSE(d->get<bool>("writeCompression"));
    EXPECT_EQ(d->subDict("FoamFile").get<std::string>("location"), "system");
    const Dictionary& ih = d->subDict("functions").subDict("interfaceHeight1");
    EXPECT_EQ(ih.name(), "functions.interfaceHeight1");
    auto loc = ih.get<std::vector<Vec2>>("locations");
    ASSERT_EQ(loc.size(), 2u);
    EXPECT_DOUBLE_EQ(loc[1].x, 0.5);
    EXPECT_EQ(ih.get<std::vector<std::string>>("libs")[0], "libfieldFunctionObjects.so");
}

TEST(Dictionary, ReadsBlockMeshDictWithMultiLineListsAndCountedList) {
    auto d = readDictionary(std::string(NAMI_TEST_DATA) + "/openfoam/blockMeshDict");
    EXPECT_DOUBLE_EQ(d->get<double>("convertToMeters"), 0.146);
    EXPECT_EQ(d->get<std::vector<Vec2>>("vertices").size(), 4u);
    EXPECT_EQ(d->subDict("defaultPatch").get<std::string>("type"), "empty");
    EXPECT_TRUE(d->found("values"));
}

TEST(Dictionary, ScalarsVectorsListsBooleansComments) {
    auto d = parse("a 1.5e-3; // comment\n/* block\ncomment */ b (1 2);\nc 3(1 2 3);\n"
                   "s \"with space\"; on1 on; off1 off; t true; f false; y yes; n no;\n"
                   "pts ((0 0) (1 0.5) (2 1 3));\n");
    EXPECT_DOUBLE_EQ(d->get<double>("a"), 1.5e-3);
    EXPECT_DOUBLE_EQ(d->get<Vec2>("b").z, 2.0);
    EXPECT_EQ(d->get<std::vector<double>>("c"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d->get<std::string>("s"), "with space");
    EXPECT_TRUE(d->get<bool>("on1") && d->get<bool>("t") && d->get<bool>("y"));
    EXPECT_FALSE(d->get<bool>("off1") || d->get<bool>("f") || d->get<bool>("n"));
    auto pts = d->get<std::vector<Vec2>>("pts");
    ASSERT_EQ(pts.size(), 3u);
    EXPECT_DOUBLE_EQ(pts[2].x, 2.0);
    EXPECT_DOUBLE_EQ(pts[2].z, 3.0); // (x y z): y is spanwise, dropped in 2-D
    EXPECT_DOUBLE_EQ(d->getOrDefault<double>("missing", 7.0), 7.0);
}

TEST(Dictionary, MacrosScopedAndMerged) {
    auto d = parse("depth 0.5;\n"
                   "wave { H 0.1; T 2; }\n"
                   "copy $depth;\n"
                   "scoped $wave.H;\n"
                   "braces ${wave.T};\n"
                   "sub { inner $depth; up $..depth; top $:wave.T; }\n"
                   "merged { $wave; T 3; }\n"
                   "whole $wave;\n");
    EXPECT_DOUBLE_EQ(d->get<double>("copy"), 0.5);
    EXPECT_DOUBLE_EQ(d->get<double>("scoped"), 0.1);
    EXPECT_DOUBLE_EQ(d->get<double>("braces"), 2.0);
    EXPECT_DOUBLE_EQ(d->subDict("sub").get<double>("inner"), 0.5);
    EXPECT_DOUBLE_EQ(d->subDict("sub").get<double>("up"), 0.5);
    EXPECT_DOUBLE_EQ(d->subDict("sub").get<double>("top"), 2.0);
    EXPECT_DOUBLE_EQ(d->subDict("merged").get<double>("H"), 0.1);
    EXPECT_DOUBLE_EQ(d->subDict("merged").get<double>("T"), 3.0); // override after $wave
    EXPECT_DOUBLE_EQ(d->subDict("whole").get<double>("T"), 2.0);
}

TEST(Dictionary, IncludeRelativeToIncludingFile) {
    const std::string dir = tempDir("include");
    std::filesystem::create_directories(dir + "/system");
    writeFile(dir + "/system/waves", "H 0.12;\nT 1.8;\n");
    writeFile(dir + "/system/main", "#include \"waves\"\nL $H;\n");
    auto d = readDictionary(dir + "/system/main", "system/main");
    EXPECT_DOUBLE_EQ(d->get<double>("H"), 0.12);
    EXPECT_DOUBLE_EQ(d->get<double>("L"), 0.12);
}

TEST(DictionaryErrors, BadNumberNamesFileLineKeyword) {
    auto d = parse("a 1;\n\nendTime ten;\n");
    try {
        d->get<double>("endTime");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "system/testDict:3: keyword 'endTime' expects a number, got 'ten'");
    }
}

TEST(DictionaryErrors, MissingSemicolonMidFile) {
    const std::string msg = parseError("x 0;\na 1\nb 2;\n");
    EXPECT_NE(msg.find("system/testDict:2:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("missing ';'"), std::string::npos) << msg;
    EXPECT_NE(
        parseError("a 1;\nb 2").find("system/testDict:2: keyword 'b': missing ';' at end of file"),
        std::string::npos);
    EXPECT_NE(parseError("d { a 1 }\n").find("missing ';' before '}'"), std::string::npos);
}

TEST(DictionaryErrors, UnterminatedBraceAndComment) {
    EXPECT_EQ(parseError("a 1;\nsub\n{\n  b 2;\n"),
              "system/testDict:3: '{' opened here is never closed (missing '}')");
    EXPECT_EQ(parseError("a 1;\n/* open\n b 2;\n"),
              "system/testDict:2: unterminated /* comment */");
    EXPECT_EQ(parseError("a 1;\n}\n"), "system/testDict:2: '}' without a matching '{'");
    EXPECT_EQ(parseError("a (1 2;\n"),
              "system/testDict:1: keyword 'a': missing ';' at end of file");
    EXPECT_EQ(parseError("s \"open;\n"), "system/testDict:1: unterminated string");
}

TEST(DictionaryErrors, DuplicateKeyword) {
    EXPECT_EQ(parseError("endTime 1;\ndeltaT 0.1;\nendTime 2;\n"),
              "system/testDict:3: keyword 'endTime' given twice in dictionary 'testDict' (first "
              "at line 1)");
}

TEST(DictionaryErrors, IncludeLoopAndMissingInclude) {
    const std::string dir = tempDir("loop");
    writeFile(dir + "/a", "x 1;\n#include \"b\"\n");
    writeFile(dir + "/b", "y 1;\n#include \"a\"\n");
    try {
        readDictionary(dir + "/a", "a");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "b:2: #include loop: 'a' includes itself");
    }
    EXPECT_EQ(parseError("#include \"nope\"\n", dir),
              "system/testDict:1: cannot open included file 'system/nope'");
}

TEST(DictionaryErrors, UnknownKeywordSuggestsNearest) {
    auto d = parse("endTime 1;\nwriteIntervall 0.1;\n");
    try {
        d->checkKeywords({"endTime", "writeInterval", "deltaT"});
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("system/testDict:2: unknown keyword 'writeIntervall'"), std::string::npos);
        EXPECT_NE(m.find("did you mean 'writeInterval'?"), std::string::npos) << m;
    }
}

TEST(DictionaryErrors, MissingKeywordNamesDictionaryAndWhere) {
    auto d = parse("solver { kernel wendlandC2; }\n");
    try {
        d->subDict("solver").get<double>("h");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "system/testDict: missing keyword 'h' in sub-dictionary 'solver' (opened at line "
                  "1); add 'h <a number>;'");
    }
}

TEST(DictionaryErrors, ChoiceListsValidNames) {
    auto d = parse("kernel wendland;\n");
    try {
        d->getChoice("kernel", {"cubicSpline", "quinticSpline", "wendlandC2"});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "system/testDict:1: keyword 'kernel' has unknown value 'wendland'; did you mean "
                  "'wendlandC2'? valid: cubicSpline quinticSpline wendlandC2");
    }
}

TEST(DictionaryErrors, RangeChecksAndTypeErrors) {
    auto d = parse("dx -0.01;\nn 2.5;\nflag maybe;\nv (1 2 3 4);\n");
    EXPECT_THROW(d->getPositive("dx"), InputError);
    EXPECT_THROW(d->get<int>("n"), InputError);
    EXPECT_THROW(d->get<bool>("flag"), InputError);
    EXPECT_THROW(d->get<Vec2>("v"), InputError);
    EXPECT_EQ(parseError("c 3(1 2);\n"),
              "system/testDict:1: counted list says 3 items but holds 2");
    EXPECT_EQ(parseError("c $nothing;\n"),
              "system/testDict:1: macro '$nothing' names no keyword defined above");
}

TEST(DictionaryWriter, RoundTrip) {
    auto d = parse("a 1.5;\nname \"two words\";\nsub { v (1 2); list ((0 0) (1 1)); }\n");
    std::ostringstream os;
    writeDictionary(os, *d, "testDict");
    auto back = parse(os.str());
    EXPECT_DOUBLE_EQ(back->get<double>("a"), 1.5);
    EXPECT_EQ(back->get<std::string>("name"), "two words");
    EXPECT_DOUBLE_EQ(back->subDict("sub").get<Vec2>("v").z, 2.0);
    EXPECT_EQ(back->subDict("sub").get<std::vector<Vec2>>("list").size(), 2u);
    EXPECT_EQ(back->subDict("FoamFile").get<std::string>("object"), "testDict");
}

// Found by the fuzzer: a string holding a quote or a backslash must be written escaped.
TEST(DictionaryWriter, QuotesAndBackslashesInStringsRoundTrip) {
    auto d = parse("q \"say \\\"hi\\\"\"; path \"C:\\\\dir\";\n");
    EXPECT_EQ(d->get<std::string>("q"), "say \"hi\"");
    EXPECT_EQ(d->get<std::string>("path"), "C:\\dir");
    std::ostringstream os;
    writeEntries(os, *d);
    auto back = parse(os.str());
    EXPECT_EQ(back->get<std::string>("q"), "say \"hi\"");
    EXPECT_EQ(back->get<std::string>("path"), "C:\\dir");
}
