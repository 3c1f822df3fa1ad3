// Registering a second plugin under a name that is already taken is an error
// with a message naming the name and both plugins, and the first plugin stays
// registered: in a registry of the test's own and in a real one ('box').
#include <fdas/solid/geometry/interface.h>

#include <stdexcept>

#include "plugin_test_tools.h"
#include "tests.h"

using namespace dealii;

namespace
{
  /// A minimal plugin interface; which() tells the two plugins apart.
  struct Base
  {
    virtual ~Base() = default;
    virtual int
    which() const = 0;
  };

  template <int n>
  struct Plugin : Base
  {
    int
    which() const override
    {
      return n;
    }
  };

  template <int n>
  std::unique_ptr<Base>
  make()
  {
    return std::make_unique<Plugin<n>>();
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                          log;
  using Registry           = fdas::PluginRegistry<Base>;
  const auto no_parameters = [](ParameterHandler &) {};

  Registry::register_plugin("a", "first plugin", no_parameters, &make<1>);
  Registry::register_plugin("b", "another plugin", no_parameters, &make<2>);
  const std::string message = expect_exception<std::logic_error>([&]() {
    Registry::register_plugin("a", "second plugin", no_parameters, &make<3>);
  });
  deallog << "duplicate: " << message << std::endl;
  check(message.find("'a'") != std::string::npos &&
          message.find("'first plugin'") != std::string::npos &&
          message.find("'second plugin'") != std::string::npos,
        "the error names the name and both plugins");
  check(Registry::pattern_string() == "a|b" &&
          Registry::create("a", "test")->which() == 1,
        "the first plugin 'a' stays registered");

  // A real registry: a new geometry named 'box' is refused.
  using Geometries        = fdas::PluginRegistry<fdas::Geometry::Interface<2>>;
  const std::string names = Geometries::pattern_string();
  const std::string message2 = expect_exception<std::logic_error>([&]() {
    Geometries::register_plugin(
      "box",
      "a second box",
      [](ParameterHandler &) {},
      []() -> std::unique_ptr<fdas::Geometry::Interface<2>> {
        return nullptr;
      });
  });
  check(message2.find("'box'") != std::string::npos &&
          message2.find("'a second box'") != std::string::npos,
        "a second geometry 'box' is refused",
        message2);
  check(Geometries::pattern_string() == names &&
          make_plugin<fdas::Geometry::Interface<2>>("box", "") != nullptr,
        "the registered 'box' still builds");
  return n_failed_checks() != 0;
}
