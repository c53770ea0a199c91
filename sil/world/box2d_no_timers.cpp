// Box2D without its profiling timers, for oa-sil only (linked into the executable, not into
// sil_world): b2World::Step() and the contact solver time every phase with b2Timer for
// b2World::GetProfile(), two gettimeofday() calls a phase, about 3 % of a geometric run. The
// harness never reads the profile, and no Box2D result depends on it. Debian's libbox2d calls
// b2Timer through the PLT, so the executable's definitions below take the place of the
// library's (ELF symbol interposition); the profile then reads 0 ms everywhere.
#include <box2d/b2_timer.h>

b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0)
{
}

void b2Timer::Reset()
{
}

float b2Timer::GetMilliseconds() const
{
	return 0.0f;
}
