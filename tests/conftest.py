"""Shared fixtures."""

import pytest

import batlib


@pytest.fixture(params=batlib.PROFILES)
def profile_name(request):
    return request.param
