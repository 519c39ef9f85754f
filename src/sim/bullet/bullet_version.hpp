#pragma once
// The Bullet that src/sim/bullet/ was written against: 3.24 (Debian 3.24+dfsg, whose
// LinearMath/btScalar.h defines BT_BULLET_VERSION 324), double precision. The classes here read
// protected members of Bullet's solver and world and repeat the order and arithmetic of Bullet's
// own code (README.md in this folder), which another version may change without a compile error;
// so any other version stops the build here. Every header of this folder includes this one.

#include <LinearMath/btScalar.h>

#define AEROWRENCH_BULLET_VERSION_EXPECTED 324

// clang-format off
#if BT_BULLET_VERSION != AEROWRENCH_BULLET_VERSION_EXPECTED
#define AEROWRENCH_BULLET_STRINGIFY_(x) #x
#define AEROWRENCH_BULLET_STRINGIFY(x) AEROWRENCH_BULLET_STRINGIFY_(x)
#pragma message("src/sim/bullet/: this Bullet has BT_BULLET_VERSION " \
                AEROWRENCH_BULLET_STRINGIFY(BT_BULLET_VERSION) ", expected " \
                AEROWRENCH_BULLET_STRINGIFY(AEROWRENCH_BULLET_VERSION_EXPECTED))
#error "src/sim/bullet/ is written against Bullet 3.24 (BT_BULLET_VERSION 324) and this Bullet is another version (the note names it). Configure with -DAEROWRENCH_BULLET_EXTENSIONS=OFF to build without src/sim/bullet/ (stock btMultiBodyConstraintSolver and btMultiBodyDynamicsWorld; world.contact_solver: bullet), or port src/sim/bullet/ (its README.md) and change AEROWRENCH_BULLET_VERSION_EXPECTED."
#endif
// clang-format on

static_assert(sizeof(btScalar) == sizeof(double),
              "src/sim/bullet/ needs double-precision Bullet (pkg-config bullet-float64, "
              "BT_USE_DOUBLE_PRECISION): it reads Bullet's btScalar arrays as double");
