# A DH table without rows.
name: arm
dh:
  convention: standard
