// robosim's text is locale-free (1.5 is "1.5"), but the C library's snprintf and strtod follow the
// thread's LC_NUMERIC, which a host script may set: after locale.setlocale(LC_ALL, "de_DE.UTF-8"),
// 1.5 would become "1,5" and be refused. The module's entry points run in the "C" locale on the
// calling thread (uselocale: other threads, and the host after the call, keep theirs).
#pragma once

#include <clocale>
#include <locale.h>

namespace robosim::python {

class ClassicLocale {
 public:
  ClassicLocale() : previous_(uselocale(classic())) {}
  ~ClassicLocale() {
    if (previous_) uselocale(previous_);
  }
  ClassicLocale(const ClassicLocale&) = delete;
  ClassicLocale& operator=(const ClassicLocale&) = delete;

 private:
  static locale_t classic() {
    static const locale_t c = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(nullptr));
    return c;
  }
  locale_t previous_;
};

}  // namespace robosim::python
