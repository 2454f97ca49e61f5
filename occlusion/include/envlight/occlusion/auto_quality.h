// Auto quality: the cheapest configuration that meets a tolerance (placeholder).
#pragma once
