#pragma once
// CommandLine: Boost.Program_options with OpenFOAM conventions for every executable:
// single-dash long options (-case DIR; --case also accepted), -help, -version,
// messages on stderr, non-zero exit on any error.
#include <boost/program_options.hpp>

#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

namespace nami {

class CommandLine {
public:
    CommandLine(std::string application, std::string description, bool hasCase = true);

    // Add the application's own options here before parse().
    boost::program_options::options_description& options() { return options_; }
    // Positional arguments (e.g. an input file for waveStats), optional.
    void positional(const std::string& name, int maxCount);

    // Ranges parse() checks once the options are read, each failure one error line naming
    // the option and its value: every number given must be finite (no nan, no inf), and
    // these options (double or int) must be > 0 / >= 0 where given.
    void positive(std::initializer_list<const char*> options);
    void nonNegative(std::initializer_list<const char*> options);

    // Returns false when -help or -version was answered (exit 0). Throws InputError.
    bool parse(int argc, char** argv);

    const boost::program_options::variables_map& values() const { return values_; }
    bool has(const std::string& option) const { return values_.count(option) > 0; }
    template <class T> T get(const std::string& option) const { return values_[option].as<T>(); }
    // The -case folder (default "."), checked to exist.
    std::string caseDir() const;
    const std::string& application() const { return application_; }

private:
    std::string application_, description_;
    bool hasCase_;
    boost::program_options::options_description options_;
    boost::program_options::positional_options_description positional_;
    boost::program_options::variables_map values_;
    std::vector<std::string> positive_, nonNegative_;

    void checkRanges() const;
};

// Runs 'body' and turns every escaping error into one line on stderr and exit code 1.
int runGuarded(const std::string& application, const std::function<int()>& body);

} // namespace nami
