# Script-level tests are added here as features land.
