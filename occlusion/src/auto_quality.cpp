// Auto quality (placeholder).
#include "envlight/occlusion/auto_quality.h"
