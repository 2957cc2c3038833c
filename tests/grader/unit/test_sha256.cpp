// SHA-256 against the test vectors of FIPS 180-4 / NIST.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "grader/images/sha256.h"

using rt::grader::sha256_hex;

TEST_SUITE("sha256") {
    TEST_CASE("the standard test vectors") {
        CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
        CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
        CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
        CHECK(sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu") ==
              "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
        CHECK(sha256_hex(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    }

    TEST_CASE("added in pieces of every size: the same digest") {
        const std::string text(200, 'x');
        for (std::size_t piece : {1u, 7u, 55u, 56u, 63u, 64u, 65u, 199u}) {
            rt::grader::Sha256 hash;
            for (std::size_t k = 0; k < text.size(); k += piece) hash.add(text.substr(k, piece));
            CHECK(hash.hex() == sha256_hex(text));
        }
    }

    TEST_CASE("a file that cannot be read is an error") {
        CHECK_THROWS_AS(rt::grader::sha256_file("no/such/file"), std::runtime_error);
    }
}
