#ifndef fdas_core_plugin_registry_h
#define fdas_core_plugin_registry_h

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>

#include <fdas/core/input_error.h>

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace fdas
{
  /**
   * A registry of plugins deriving from @p Base, ASPECT style: each plugin
   * registers a name, a description, a function that declares its parameter
   * subsection and a factory. The list of valid names in a .prm file
   * (Patterns::Selection) comes from here.
   */
  template <class Base>
  class PluginRegistry
  {
  public:
    /// Declares the plugin's own parameters (inside the subsection it is
    /// given).
    using DeclareFunction = std::function<void(dealii::ParameterHandler &)>;
    /// Creates a default-constructed plugin; parse_parameters() is called next.
    using Factory = std::function<std::unique_ptr<Base>()>;

    /// Registers a plugin; called at static initialization by the macros
    /// below. A name that is already registered is an error (std::logic_error
    /// naming both plugins): the second plugin would silently replace the
    /// first.
    static bool
    register_plugin(const std::string     &name,
                    const std::string     &description,
                    const DeclareFunction &declare,
                    const Factory         &factory)
    {
      const auto [it, inserted] =
        entries().emplace(name, Entry{description, declare, factory});
      if (!inserted)
        throw std::logic_error(
          "fdas: two plugins of one kind are registered under the name '" +
          name + "' ('" + it->second.description + "' and '" + description +
          "'); give the new plugin a name of its own.");
      return true;
    }

    /// The names of all registered plugins, separated by '|'.
    static std::string
    pattern_string()
    {
      std::string s;
      for (const auto &e : entries())
        s += (s.empty() ? "" : "|") + e.first;
      return s;
    }

    /// A Patterns::Selection of all registered names.
    static dealii::Patterns::Selection
    selection()
    {
      return dealii::Patterns::Selection(pattern_string());
    }

    /// A documentation string listing every plugin with its description.
    static std::string
    documentation(const std::string &what)
    {
      std::string s = "Select the " + what + ". Available:";
      for (const auto &e : entries())
        s += "\n  " + e.first + ": " + e.second.description;
      return s;
    }

    /// Declares, for every plugin, a subsection named after it.
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      for (const auto &e : entries())
        {
          prm.enter_subsection(e.first);
          e.second.declare(prm);
          prm.leave_subsection();
        }
    }

    /// Creates the plugin @p name; throws an InputError if it is unknown.
    static std::unique_ptr<Base>
    create(const std::string &name, const std::string &parameter)
    {
      const auto it = entries().find(name);
      if (it == entries().end())
        throw InputError(parameter,
                         "unknown name '" + name +
                           "'; valid names are: " + pattern_string());
      return it->second.factory();
    }

  private:
    struct Entry
    {
      std::string     description;
      DeclareFunction declare;
      Factory         factory;
    };

    // Function-local static: safe against static-initialization order.
    static std::map<std::string, Entry> &
    entries()
    {
      static std::map<std::string, Entry> map;
      return map;
    }
  };
} // namespace fdas

#define FDAS_PLUGIN_CONCAT_(a, b) a##b
#define FDAS_PLUGIN_CONCAT(a, b) FDAS_PLUGIN_CONCAT_(a, b)

/**
 * Registers the dim-templated plugin class @p classname (derived from the
 * dim-templated interface @p interface) for dim = 2 and 3 under @p name.
 * The class provides `static void declare_parameters(ParameterHandler &)`.
 */
#define FDAS_REGISTER_PLUGIN(interface, classname, name, description) \
  namespace                                                           \
  {                                                                   \
    const bool FDAS_PLUGIN_CONCAT(fdas_registered_2d_, __LINE__) =    \
      ::fdas::PluginRegistry<interface<2>>::register_plugin(          \
        name,                                                         \
        description,                                                  \
        &classname<2>::declare_parameters,                            \
        []() -> std::unique_ptr<interface<2>> {                       \
          return std::make_unique<classname<2>>();                    \
        });                                                           \
    const bool FDAS_PLUGIN_CONCAT(fdas_registered_3d_, __LINE__) =    \
      ::fdas::PluginRegistry<interface<3>>::register_plugin(          \
        name,                                                         \
        description,                                                  \
        &classname<3>::declare_parameters,                            \
        []() -> std::unique_ptr<interface<3>> {                       \
          return std::make_unique<classname<3>>();                    \
        });                                                           \
  }

#endif
