#include "nami/core/CommandLine.hpp"

#include "nami/core/InputError.hpp"
#include "nami/core/Version.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;

namespace nami {

CommandLine::CommandLine(std::string application, std::string description, bool hasCase)
    : application_(std::move(application)), description_(std::move(description)), hasCase_(hasCase),
      options_("Options") {
    options_.add_options()("help", "print this help and exit")("version",
                                                               "print the version and exit");
    if (hasCase_)
        options_.add_options()("case", po::value<std::string>()->default_value("."),
                               "case directory");
}

void CommandLine::positional(const std::string& name, int maxCount) {
    positional_.add(name.c_str(), maxCount);
}

void CommandLine::positive(std::initializer_list<const char*> options) {
    positive_.insert(positive_.end(), options.begin(), options.end());
}

void CommandLine::nonNegative(std::initializer_list<const char*> options) {
    nonNegative_.insert(nonNegative_.end(), options.begin(), options.end());
}

void CommandLine::checkRanges() const {
    auto number = [](const boost::any& v, double& out) {
        if (v.type() == typeid(double)) return out = boost::any_cast<double>(v), true;
        if (v.type() == typeid(int)) return out = boost::any_cast<int>(v), true;
        return false;
    };
    auto fail = [&](const std::string& option, double value, const std::string& what) {
        std::ostringstream text;
        text << application_ << ": -" << option << " " << value << " " << what << " (see "
             << application_ << " -help)";
        throw InputError(text.str());
    };
    for (const auto& [option, v] : values_) {
        double x;
        if (!v.defaulted() && number(v.value(), x) && !std::isfinite(x))
            fail(option, x, "is not a finite number");
    }
    for (const std::string& option : positive_) {
        double x;
        if (values_.count(option) && number(values_[option].value(), x) && !(x > 0))
            fail(option, x, "must be > 0");
    }
    for (const std::string& option : nonNegative_) {
        double x;
        if (values_.count(option) && number(values_[option].value(), x) && !(x >= 0))
            fail(option, x, "must be >= 0");
    }
}

bool CommandLine::parse(int argc, char** argv) {
    try {
        const auto style =
            po::command_line_style::unix_style | po::command_line_style::allow_long_disguise;
        po::store(po::command_line_parser(argc, argv)
                      .options(options_)
                      .positional(positional_)
                      .style(style)
                      .run(),
                  values_);
        // -help and -version answer before the required options are asked for.
        if (values_.count("help")) {
            std::cout << "Usage: " << application_ << " [OPTIONS]\n\n"
                      << description_ << "\n\n"
                      << options_ << "\n";
            return false;
        }
        if (values_.count("version")) {
            std::cout << application_ << " (NamiSPH) " << version() << "\n";
            return false;
        }
        po::notify(values_);
    } catch (const po::error& e) {
        throw InputError(application_ + ": " + e.what() + " (see " + application_ + " -help)");
    }
    checkRanges();
    return true;
}

std::string CommandLine::caseDir() const {
    const std::string dir = values_["case"].as<std::string>();
    if (!std::filesystem::is_directory(dir))
        throw InputError(application_ + ": case directory '" + dir + "' does not exist");
    return dir;
}

int runGuarded(const std::string& application, const std::function<int()>& body) {
    try {
        return body();
    } catch (const InputError& e) {
        std::cerr << "Error: " << e.what() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "Error: " << application << ": " << e.what() << "\n";
    }
    return 1;
}

} // namespace nami
