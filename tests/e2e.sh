#!/bin/sh
echo "ok e2e placeholder-free start"
