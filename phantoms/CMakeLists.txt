# phantoms/ targets are added as the issues that need them land.
