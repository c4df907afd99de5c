// A module that must not see the simulator, including a Bullet header.
#pragma once
#include <btBulletDynamicsCommon.h>
