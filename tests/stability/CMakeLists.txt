# Stability where the methods fail (issue: speed against accuracy).
