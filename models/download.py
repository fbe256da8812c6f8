"""The zoo's HTTP downloader (a pooch downloader): redirects stay on the zoo's host, an HTTP
error or a truncated transfer is refused, naming the URL.

pooch's own downloader follows redirects to any host and reports errors as requests
exceptions; a zoo file may only come from the host its index names (checksums then guard the
bytes).
"""

from __future__ import annotations

from urllib.parse import urljoin, urlparse

from planner.errors import DyncontactError

MAX_REDIRECTS = 5
TIMEOUT_S = 60.0
CHUNK = 1 << 16


class ZooDownloadError(DyncontactError):
    """A zoo file could not be downloaded whole from the zoo's host (nothing was kept)."""


def _origin(url: str) -> tuple[str, str]:
    u = urlparse(url)
    return u.scheme, u.netloc.lower()


def http_downloader(url: str, output_file: str, pooch_obj=None) -> None:
    """Stream ``url`` into ``output_file`` (pooch's downloader signature).

    Raises:
        ZooDownloadError: an HTTP status other than 200, a redirect to another scheme, host or
            port, more than ``MAX_REDIRECTS`` redirects, or fewer bytes than the
            Content-Length (a truncated transfer); names the URL.
    """
    import requests

    current = url
    for _ in range(MAX_REDIRECTS + 1):
        try:
            resp = requests.get(current, stream=True, allow_redirects=False, timeout=TIMEOUT_S)
        except requests.RequestException as exc:
            raise ZooDownloadError(f"{url}: download failed ({exc})") from exc
        with resp:
            if resp.is_redirect:
                target = urljoin(current, resp.headers.get("Location", ""))
                if _origin(target) != _origin(url):
                    raise ZooDownloadError(
                        f"{url}: redirected to another host ({target}); zoo files come only "
                        f"from {_origin(url)[1]}"
                    )
                current = target
                continue
            if resp.status_code != 200:
                raise ZooDownloadError(f"{url}: HTTP {resp.status_code} {resp.reason}")
            _stream(resp, url, output_file)
            return
    raise ZooDownloadError(f"{url}: more than {MAX_REDIRECTS} redirects")


def _stream(resp, url: str, output_file: str) -> None:
    import requests

    expected = resp.headers.get("Content-Length")
    got = 0
    try:
        with open(output_file, "wb") as f:
            for chunk in resp.iter_content(CHUNK):
                f.write(chunk)
                got += len(chunk)
    except requests.RequestException as exc:  # the connection closed before the last byte
        raise ZooDownloadError(
            f"{url}: truncated transfer after {got} of {expected or '?'} bytes ({exc})"
        ) from exc
    if expected is not None and expected.isdigit() and got != int(expected):
        raise ZooDownloadError(f"{url}: truncated transfer: {got} of {expected} bytes")
