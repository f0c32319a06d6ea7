/**
 * @file tsCoreTestScale.h
 * @brief How much of their work the core's big tests do: 1 in normal
 * builds, a fifth under AddressSanitizer (whose Debug builds run 20-50x
 * slower); the environment variable TENSORSCOPE_CORE_TEST_SCALE (a factor)
 * overrides both.
 */
#ifndef tsCoreTestScale_h
#define tsCoreTestScale_h

#include <cstdlib>

namespace tstest
{
inline double CoreTestScale()
{
  double scale = 1.0;
#if defined(__SANITIZE_ADDRESS__)
  scale = 0.2;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  scale = 0.2;
#endif
#endif
  if (const char* env = std::getenv("TENSORSCOPE_CORE_TEST_SCALE"))
  {
    const double s = std::atof(env);
    if (s > 0.0)
    {
      scale = s;
    }
  }
  return scale;
}
} // namespace tstest

#endif
