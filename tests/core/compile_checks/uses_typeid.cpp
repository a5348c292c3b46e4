// Must NOT compile with the core's flags (-fno-rtti): a CTest case expects the failure.
#include <typeinfo>

struct Base {
  virtual ~Base() = default;
};
struct Derived : Base {};

bool is_derived(const Base& b) { return typeid(b) == typeid(Derived); }
