// SPDX-License-Identifier: GPL-3.0-or-later
// `parallax python SCRIPT [ARGS...]`: run a Python script with the parallax package importable.
#include "pxCliCommand.h"
#include "pxError.h"
#include "pxReporter.h"

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <vector>

#include <unistd.h>

namespace parallax
{
namespace
{
class PythonCommand : public CliCommand
{
public:
  CLI::App* setup(CLI::App& app) override
  {
    CLI::App* sub = app.add_subcommand(
      "python", "Run a Python script with 'import parallax' available (Debian's python3 with VTK)");
    sub->add_option("script", this->Script, "Python script")->required();
    sub->add_option("args", this->Arguments, "Arguments for the script");
    sub->prefix_command(); // everything after the script goes to it
    return sub;
  }

  int run(std::ostream&, std::ostream& err, Reporter&) override
  {
#ifndef PARALLAX_PYTHON_EXECUTABLE
    (void)err;
    throw Error("python", "this Parallax was built without the Python package");
#else
    namespace fs = std::filesystem;
    if (!fs::is_regular_file(this->Script))
    {
      throw Error(this->Script, "no such script");
    }
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const fs::path site = (exe.parent_path() / ".." / PARALLAX_PYTHON_SITE).lexically_normal();
    std::string path = site.string();
    if (const char* old = std::getenv("PYTHONPATH"))
    {
      if (*old)
      {
        path += ":" + std::string(old);
      }
    }
    ::setenv("PYTHONPATH", path.c_str(), 1);
    std::vector<std::string> words = { PARALLAX_PYTHON_EXECUTABLE, this->Script };
    for (const auto& a : this->Arguments)
    {
      words.push_back(a);
    }
    for (const auto& a : this->Extra)
    {
      words.push_back(a);
    }
    std::vector<char*> argv;
    for (auto& w : words)
    {
      argv.push_back(w.data());
    }
    argv.push_back(nullptr);
    err.flush();
    ::execv(argv[0], argv.data());
    throw Error(PARALLAX_PYTHON_EXECUTABLE, std::string("cannot start: ") + std::strerror(errno));
#endif
  }

private:
  std::string Script;
  std::vector<std::string> Arguments;
  std::vector<std::string> Extra;
};

const bool registered = registerCliCommand([] { return std::make_unique<PythonCommand>(); });
} // namespace
} // namespace parallax
